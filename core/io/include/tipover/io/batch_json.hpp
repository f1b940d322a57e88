// Batches of scenarios (docs/batch.md): the list file, each scenario's summary as one JSON
// line, and the parts of a sharded batch with their merge.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/simulate.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/shard.hpp"

namespace tipover {

struct BatchEntry {
  std::string written;  // the path as the list writes it
  std::string file;     // resolved against the list's folder
};

// One scenario file per line; blank lines and lines starting with '#' are skipped. Throws
// InputError naming `listFile` when it names no scenario.
[[nodiscard]] std::vector<BatchEntry> parseScenarioList(const std::string& text,
                                                        const std::string& listFile);

// The fingerprint of a batch: the list and every scenario's text.
[[nodiscard]] std::string batchFingerprint(const std::string& listText,
                                           const std::vector<std::string>& scenarioTexts);

// {"index", "file" (as the list writes it), then simulationSummaryJson's keys without the timing}
// on one line.
[[nodiscard]] std::string batchSummaryLine(long index, const std::string& written,
                                           const Scenario& scenario,
                                           const SimulationSummary& summary);

// A part: its header line, then `lines` (each ending in a newline) for items [first,
// first + lines.size()) of `items`.
[[nodiscard]] std::string batchPartJsonl(const std::string& fingerprint, const Shard& shard,
                                         long items, long first,
                                         const std::vector<std::string>& lines);

// The whole batch (as shard 0/1 writes it) from its parts; throws InputError naming the file
// and the key when the parts are not one batch, one is missing, repeated or incomplete.
[[nodiscard]] std::string mergeBatchParts(const std::vector<std::string>& texts,
                                          const std::vector<std::string>& files);

}  // namespace tipover
