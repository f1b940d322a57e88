// Sharded runs (maps and batches): which slice a run computes, and the fingerprint that tells
// the parts of one run from those of another.
#pragma once

#include <string>

namespace tipover {

struct Shard {
  int index = 0;  // I, 0 <= I < N
  int count = 1;  // N
};

// "I/N" with 0 <= I < N; throws InputError naming `option` otherwise.
[[nodiscard]] Shard parseShard(const std::string& text, const std::string& option);

// 64-bit FNV-1a of `text` as 16 hex digits.
[[nodiscard]] std::string fingerprintOf(const std::string& text);

}  // namespace tipover
