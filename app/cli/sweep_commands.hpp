// `tipover map` (stability maps, docs/map-spec.md) and `tipover batch` (scenarios in bulk,
// docs/batch.md): sharded runs, their merges, and a progress bar.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tipover/io/scenario_json.hpp"
#include "tipover/io/shard.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

// Loads the robot a spec or a scenario file (named in messages) names: the app layer's
// simulationLoadOptions, with main.cpp's warnings.
using RobotLoader = std::function<LoadedRobot(const ScenarioRobot&, const std::string& file)>;

inline constexpr std::string_view kMapUsage =
    "Usage: tipover map --spec FILE [--csv PATH] [--png PATH] [--svg PATH] [--threads N] "
    "[--quiet]\n"
    "       tipover map --spec FILE --shard I/N --out PART.jsonl [--threads N] [--quiet]\n"
    "       tipover map merge PART.jsonl... [--csv PATH] [--png PATH] [--svg PATH]\n";
inline constexpr std::string_view kBatchUsage =
    "Usage: tipover batch --scenarios LIST [--shard I/N] [--out PATH] [--threads N] [--quiet]\n"
    "       tipover batch merge PART.jsonl... [--out PATH]\n";

// The command's arguments after its name. Returns the exit status; throws UsageProblem for a
// mistake on the command line, InputError or ModelError for an unusable file.
int runMapCommand(const std::vector<std::string>& args, const RobotLoader& load);
int runBatchCommand(const std::vector<std::string>& args, const RobotLoader& load);

// Their --help.
[[nodiscard]] std::string mapHelp();
[[nodiscard]] std::string batchHelp();

// A mistake on the command line of map or batch; main prints it with the usage.
struct UsageProblem {
  std::string problem;
  std::string_view usage;
};

// The options of map and batch, parsed alike; which ones a command takes it checks itself.
struct SweepOptions {
  bool merge = false;              // "merge" came first
  std::vector<std::string> parts;  // merge: the parts
  std::string input;               // --spec or --scenarios
  std::string csv, png, svg, out;
  std::optional<Shard> shard;
  int threads = 0;  // 0: one per hardware thread
  bool quiet = false;
};
[[nodiscard]] SweepOptions parseSweepOptions(const std::vector<std::string>& args,
                                             const char* inputOption, std::string_view usage);

// The texts of the files.
[[nodiscard]] std::vector<std::string> readAll(const std::vector<std::string>& files);

}  // namespace tipover
