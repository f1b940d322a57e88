#include "parts.hpp"

#include <cstdio>

#include "tipover/core/sweep.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/shard.hpp"

namespace tipover::parts {
namespace {

template <typename T>
T field(const Json& header, const char* key, const std::string& file) {
  const auto it = header.find(key);
  if (it == header.end())
    throw InputError(ErrorKind::MissingKey, file, key, "missing from the part's header");
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(ErrorKind::WrongType, file, key, "has the wrong type in the part's header");
  }
}

}  // namespace

Json headerJson(const char* kind, const Header& header) {
  return {{kind, 1},
          {"fingerprint", header.fingerprint},
          {"shard", header.shard},
          {"shards", header.shards},
          {"items", header.items},
          {"first", header.first},
          {"count", header.count}};
}

Json line(const std::string& text, const std::string& file, long number) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw InputError(ErrorKind::Syntax, file, "line " + std::to_string(number),
                     "not a JSON line of a part");
  }
}

Part split(const std::string& text, const std::string& file, const char* kind) {
  Part part;
  std::size_t start = 0;
  long number = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    std::string item =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    if (++number > 1) {
      part.lines.push_back(std::move(item));
      continue;
    }
    part.header = line(item, file, 1);
    if (!part.header.is_object() || !part.header.contains(kind))
      throw InputError(ErrorKind::Syntax, file, "line 1",
                       std::string("not the header of a ") + kind + " part");
  }
  if (number == 0) throw InputError(ErrorKind::Syntax, file, "", "empty: not a part");
  Header& h = part.fields;
  h.fingerprint = field<std::string>(part.header, "fingerprint", file);
  h.shard = field<int>(part.header, "shard", file);
  h.shards = field<int>(part.header, "shards", file);
  h.items = field<long>(part.header, "items", file);
  h.first = field<long>(part.header, "first", file);
  h.count = field<long>(part.header, "count", file);
  return part;
}

std::vector<std::size_t> order(const std::vector<Part>& parts,
                               const std::vector<std::string>& files) {
  if (parts.empty()) throw InputError(ErrorKind::MissingKey, "merge", "", "no parts given");
  const Header& first = parts[0].fields;
  if (first.shards < 1)
    throw InputError(ErrorKind::OutOfRange, files[0], "shards", "must be at least 1");
  std::vector<long> owner(static_cast<std::size_t>(first.shards), -1);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Header& h = parts[p].fields;
    if (h.fingerprint != first.fingerprint)
      throw InputError(ErrorKind::Structure, files[p], "fingerprint",
                       "a part of another spec (" + h.fingerprint + ", while " + files[0] +
                           " has " + first.fingerprint + ")");
    if (h.shards != first.shards || h.items != first.items)
      throw InputError(ErrorKind::Structure, files[p], "shards",
                       "a part of " + std::to_string(h.shards) + " shards, while " + files[0] +
                           " is of " + std::to_string(first.shards));
    if (h.shard < 0 || h.shard >= h.shards)
      throw InputError(ErrorKind::OutOfRange, files[p], "shard", "not below shards");
    long& slot = owner[static_cast<std::size_t>(h.shard)];
    if (slot >= 0)
      throw InputError(
          ErrorKind::Structure, files[p], "shard",
          "shard " + std::to_string(h.shard) + " is also " + files[static_cast<std::size_t>(slot)]);
    slot = static_cast<long>(p);
    const CellRange range = shardRange(h.items, h.shard, h.shards);
    if (h.first != range.first || h.count != range.count ||
        static_cast<long>(parts[p].lines.size()) != range.count)
      throw InputError(ErrorKind::Structure, files[p], "count",
                       "expected " + std::to_string(range.count) +
                           " lines after the header: the part is incomplete");
  }
  std::vector<std::size_t> result;
  for (int s = 0; s < first.shards; ++s) {
    if (owner[static_cast<std::size_t>(s)] < 0)
      throw InputError(
          ErrorKind::MissingKey, files[0], "shard",
          "shard " + std::to_string(s) + " of " + std::to_string(first.shards) + " is missing");
    result.push_back(static_cast<std::size_t>(owner[static_cast<std::size_t>(s)]));
  }
  return result;
}

}  // namespace tipover::parts

namespace tipover {

Shard parseShard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  const auto whole = [&](const std::string& part, long& value) {
    if (part.empty() || part.size() > 9 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      return false;
    value = std::stol(part);
    return true;
  };
  long index = 0, count = 0;
  if (slash == std::string::npos || !whole(text.substr(0, slash), index) ||
      !whole(text.substr(slash + 1), count))
    throw InputError(ErrorKind::Syntax, option, "",
                     "'" + text + "' is not I/N (shard I of N, 0 <= I < N)");
  if (count < 1)
    throw InputError(ErrorKind::OutOfRange, option, "", "'" + text + "': N must be at least 1");
  if (index >= count)
    throw InputError(ErrorKind::OutOfRange, option, "",
                     "'" + text + "': shard I must be below N (0 <= I < N)");
  return {static_cast<int>(index), static_cast<int>(count)};
}

std::string fingerprintOf(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace tipover
