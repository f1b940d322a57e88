#include "tipover/io/batch_json.hpp"

#include <filesystem>

#include "parts.hpp"
#include "tipover/core/sweep.hpp"
#include "tipover/io/scenario_json.hpp"

namespace tipover {
namespace {

constexpr const char* kKind = "tipover_batch";

}  // namespace

std::vector<BatchEntry> parseScenarioList(const std::string& text, const std::string& listFile) {
  std::vector<BatchEntry> entries;
  const std::filesystem::path folder = std::filesystem::path(listFile).parent_path();
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    std::string line =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    line.erase(0, line.find_first_not_of(" \t\r"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (line.empty() || line[0] == '#') continue;
    const std::filesystem::path path(line);
    entries.push_back({line, path.is_relative() ? (folder / path).string() : line});
  }
  if (entries.empty())
    throw InputError(ErrorKind::MissingKey, listFile, "", "names no scenario file");
  return entries;
}

std::string batchFingerprint(const std::string& listText,
                             const std::vector<std::string>& scenarioTexts) {
  std::string text = listText;
  for (const std::string& scenario : scenarioTexts) {
    text += '\0';
    text += scenario;
  }
  return fingerprintOf(text);
}

std::string batchSummaryLine(long index, const std::string& written, const Scenario& scenario,
                             const SimulationSummary& summary) {
  parts::Json line = {{"index", index}, {"file", written}};
  const parts::Json fields = parts::Json::parse(simulationSummaryJson(scenario, summary, -1.0));
  for (const auto& [key, value] : fields.items()) line[key] = value;
  return line.dump() + "\n";
}

std::string batchPartJsonl(const std::string& fingerprint, const Shard& shard, long items,
                           long first, const std::vector<std::string>& lines) {
  const long count = static_cast<long>(lines.size());
  std::string text =
      parts::headerJson(kKind, {fingerprint, shard.index, shard.count, items, first, count})
          .dump() +
      "\n";
  for (const std::string& line : lines) text += line;
  return text;
}

std::string mergeBatchParts(const std::vector<std::string>& texts,
                            const std::vector<std::string>& files) {
  std::vector<parts::Part> split;
  for (std::size_t p = 0; p < texts.size(); ++p)
    split.push_back(parts::split(texts[p], files[p], kKind));
  const std::vector<std::size_t> order = parts::order(split, files);
  std::vector<std::string> lines;
  for (const std::size_t p : order) {
    const parts::Header& h = split[p].fields;
    for (long k = 0; k < h.count; ++k) {
      const std::string& line = split[p].lines[static_cast<std::size_t>(k)];
      const parts::Json item = parts::line(line, files[p], k + 2);
      if (!item.is_object() || item.value("index", -1L) != h.first + k)
        throw InputError(ErrorKind::Structure, files[p], "line " + std::to_string(k + 2),
                         "expected index " + std::to_string(h.first + k));
      lines.push_back(line + "\n");
    }
  }
  const parts::Header& first = split[0].fields;
  return batchPartJsonl(first.fingerprint, {0, 1}, first.items, 0, lines);
}

}  // namespace tipover
