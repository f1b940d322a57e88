// `tipover batch`: every scenario of a list simulated in closed loop, one JSON line each.
#include <iostream>
#include <map>

#include "progress.hpp"
#include "sweep_commands.hpp"
#include "tipover/core/parallel.hpp"
#include "tipover/core/sweep.hpp"
#include "tipover/io/batch_json.hpp"
#include "tipover/io/file_io.hpp"

namespace tipover {
namespace {

// The scenarios of one shard, parsed against their robots (each robot loaded once).
struct BatchWork {
  std::map<std::string, LoadedRobot> robots;
  std::vector<const Model*> models;
  std::vector<Scenario> scenarios;
};

BatchWork prepare(const std::vector<BatchEntry>& entries, const std::vector<std::string>& texts,
                  const CellRange& range, const RobotLoader& load) {
  BatchWork work;
  for (long k = range.first; k < range.first + range.count; ++k) {
    const auto s = static_cast<std::size_t>(k);
    const ScenarioRobot named = parseScenarioRobot(texts[s], entries[s].file);
    std::string key = named.model + '\n' + named.profile;
    for (const std::string& path : named.packagePaths) key += '\n' + path;
    auto it = work.robots.find(key);
    if (it == work.robots.end()) it = work.robots.emplace(key, load(named, entries[s].file)).first;
    work.models.push_back(&it->second.model);
    work.scenarios.push_back(
        parseScenarioJson(it->second.model, it->second.parameters, texts[s], entries[s].file));
  }
  return work;
}

int runBatch(const SweepOptions& options, const RobotLoader& load) {
  const std::string listText = readInputFile(options.input);
  const std::vector<BatchEntry> entries = parseScenarioList(listText, options.input);
  std::vector<std::string> files;
  for (const BatchEntry& entry : entries) files.push_back(entry.file);
  const std::vector<std::string> texts = readAll(files);
  const Shard shard = options.shard.value_or(Shard{});
  const long items = static_cast<long>(entries.size());
  const CellRange range = shardRange(items, shard.index, shard.count);
  const BatchWork work = prepare(entries, texts, range, load);
  std::vector<std::string> lines(static_cast<std::size_t>(range.count));
  ProgressBar bar("scenarios", options.quiet);
  RunControl control;
  control.progress = [&bar](long done, long total) { bar.update(done, total); };
  const auto body = [&](int /*worker*/, long item) {
    const auto s = static_cast<std::size_t>(item);
    const Scenario& scenario = work.scenarios[s];
    const SimulationSummary summary = simulate(*work.models[s], scenario).summary;
    lines[s] = batchSummaryLine(range.first + item,
                                entries[static_cast<std::size_t>(range.first + item)].written,
                                scenario, summary);
  };
  parallelFor(range.count, workerCount(options.threads, range.count), body, &control);
  bar.finish();
  const std::string text =
      batchPartJsonl(batchFingerprint(listText, texts), shard, items, range.first, lines);
  if (options.out.empty()) {
    std::cout << text;
  } else {
    writeFileAtomically(options.out, text);
  }
  return 0;
}

}  // namespace

int runBatchCommand(const std::vector<std::string>& args, const RobotLoader& load) {
  const SweepOptions options = parseSweepOptions(args, "--scenarios", kBatchUsage);
  if (!options.csv.empty() || !options.png.empty() || !options.svg.empty())
    throw UsageProblem{"batch writes JSON lines (--out), not --csv, --png or --svg", kBatchUsage};
  if (!options.merge) return runBatch(options, load);
  const std::string merged = mergeBatchParts(readAll(options.parts), options.parts);
  if (options.out.empty()) {
    std::cout << merged;
  } else {
    writeFileAtomically(options.out, merged);
  }
  return 0;
}

}  // namespace tipover
