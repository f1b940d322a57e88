// What the JSONL parts of a sharded run (maps and batches) share (private to tipover_io): a
// header line, then one line per item, and the checks that parts form one whole.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tipover::parts {

using Json = nlohmann::ordered_json;

struct Header {
  std::string fingerprint;
  int shard = 0;
  int shards = 1;
  long items = 0;  // in the whole run
  long first = 0;  // the part's block
  long count = 0;
};

// The header's fields as a JSON object, `kind` ("tipover_map") first.
[[nodiscard]] Json headerJson(const char* kind, const Header& header);

struct Part {
  Json header;
  Header fields;
  std::vector<std::string> lines;  // the items' lines
};

// Splits a part's text; throws InputError naming `file` when line 1 is not a `kind` header.
[[nodiscard]] Part split(const std::string& text, const std::string& file, const char* kind);

// The parts in shard order after checking they form one whole: one fingerprint and shard
// count, every shard once, each part's block the shard's slice and complete. Throws
// InputError naming the file and the key.
[[nodiscard]] std::vector<std::size_t> order(const std::vector<Part>& parts,
                                             const std::vector<std::string>& files);

// One item's line as JSON; throws InputError naming the file and the line.
[[nodiscard]] Json line(const std::string& text, const std::string& file, long number);

}  // namespace tipover::parts
