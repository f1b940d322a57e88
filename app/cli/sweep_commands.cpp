#include "sweep_commands.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "progress.hpp"
#include "tipover/core/parallel.hpp"
#include "tipover/core/sweep.hpp"
#include "tipover/io/batch_json.hpp"
#include "tipover/io/file_io.hpp"
#include "tipover/io/map_json.hpp"
#include "tipover/picture/heat_map.hpp"
#include "tipover/picture/map_picture.hpp"

namespace tipover {

SweepOptions parseSweepOptions(const std::vector<std::string>& args, const char* inputOption,
                               std::string_view usage) {
  SweepOptions options;
  std::size_t i = 0;
  if (!args.empty() && args[0] == "merge") {
    options.merge = true;
    i = 1;
  }
  const auto value = [&](const std::string& name) {
    if (i + 1 >= args.size()) throw UsageProblem{name + " needs a value", usage};
    return args[++i];
  };
  for (; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--quiet")
      options.quiet = true;
    else if (arg == inputOption)
      options.input = value(arg);
    else if (arg == "--csv")
      options.csv = value(arg);
    else if (arg == "--png")
      options.png = value(arg);
    else if (arg == "--svg")
      options.svg = value(arg);
    else if (arg == "--out")
      options.out = value(arg);
    else if (arg == "--shard")
      options.shard = parseShard(value(arg), "--shard");
    else if (arg == "--threads") {
      const std::string text = value(arg);
      if (text.empty() || text.size() > 4 ||
          text.find_first_not_of("0123456789") != std::string::npos)
        throw UsageProblem{"--threads: '" + text + "' is not a whole number", usage};
      options.threads = std::stoi(text);
    } else if (options.merge && arg.rfind("-", 0) != 0)
      options.parts.push_back(arg);
    else
      throw UsageProblem{"unknown argument '" + arg + "'", usage};
  }
  if (options.merge && options.parts.empty()) throw UsageProblem{"merge: no parts given", usage};
  if (options.merge && (!options.input.empty() || options.shard))
    throw UsageProblem{std::string("merge takes parts, not ") + inputOption + " or --shard", usage};
  if (!options.merge && options.input.empty())
    throw UsageProblem{std::string(inputOption) + " is required", usage};
  return options;
}

std::vector<std::string> readAll(const std::vector<std::string>& files) {
  std::vector<std::string> texts;
  for (const std::string& file : files) texts.push_back(readInputFile(file));
  return texts;
}

namespace {

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void writeMapOutputs(const SweepOptions& options, const MapLayout& layout,
                     const SweepResult& result) {
  // Everything is made before anything is written, and each file is written atomically.
  const std::string csv = options.csv.empty() ? "" : mapCsv(layout, result);
  const std::string png = options.png.empty() ? "" : heatMapPng(heatMapOf(layout, result));
  const std::string svg = options.svg.empty() ? "" : heatMapSvg(heatMapOf(layout, result));
  if (!options.csv.empty()) writeFileAtomically(options.csv, csv);
  if (!options.png.empty()) writeFileAtomically(options.png, png);
  if (!options.svg.empty()) writeFileAtomically(options.svg, svg);
}

std::string mapSummary(const MapLayout& layout, const SweepResult& result) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  long unreached = 0;
  for (long c = 0; c < result.count; ++c) {
    const auto s = static_cast<std::size_t>(c);
    if (result.reached[s] == 0) {
      ++unreached;
      continue;
    }
    low = std::min(low, result.tomMax[s]);
    high = std::max(high, result.tomMax[s]);
  }
  char text[200];
  std::snprintf(text, sizeof text, "%ld cells; TOM_max from %.1f to %.1f N·m; %ld unreachable\n",
                result.count, low, high, unreached);
  return layout.robot + ": " + text;
}

int runMap(const SweepOptions& options, const RobotLoader& load) {
  const std::string text = readInputFile(options.input);
  const LoadedRobot robot = load(parseScenarioRobot(text, options.input), options.input);
  const MapSpec spec =
      parseMapSpec(robot.model, robot.parameters, robot.model.name(), text, options.input);
  const Shard shard = options.shard.value_or(Shard{});
  const CellRange range = shardRange(cellCount(spec.sweep), shard.index, shard.count);
  SweepResult result =
      makeSweepResult(robot.model.jointCount(), spec.sweep.margins, range.first, range.count);
  ProgressBar bar("cells", options.quiet);
  RunControl control;
  control.progress = [&bar](long done, long total) { bar.update(done, total); };
  const auto start = std::chrono::steady_clock::now();
  runSweep(robot.model, robot.parameters, spec.sweep, options.threads, result, &control);
  bar.finish();
  const double elapsed = seconds(start);
  if (!options.out.empty())
    writeFileAtomically(options.out, mapPartJsonl(spec.layout, shard, result));
  if (!options.shard) writeMapOutputs(options, spec.layout, result);
  char timing[96];
  std::snprintf(timing, sizeof timing, "computed in %.3f s (%.2f µs per cell)\n", elapsed,
                elapsed * 1e6 / static_cast<double>(std::max(1L, range.count)));
  std::cout << mapSummary(spec.layout, result) << timing;
  return 0;
}

int mergeMap(const SweepOptions& options) {
  const MergedMap merged = mergeMapParts(readAll(options.parts), options.parts);
  writeMapOutputs(options, merged.layout, merged.result);
  std::cout << mapSummary(merged.layout, merged.result);
  return 0;
}

}  // namespace

int runMapCommand(const std::vector<std::string>& args, const RobotLoader& load) {
  const SweepOptions options = parseSweepOptions(args, "--spec", kMapUsage);
  if (options.shard && (!options.csv.empty() || !options.png.empty() || !options.svg.empty()))
    throw UsageProblem{"--shard writes a part (--out); merge the parts for --csv, --png, --svg",
                       kMapUsage};
  if (options.shard && options.out.empty())
    throw UsageProblem{"--shard needs --out PART.jsonl", kMapUsage};
  if (options.merge && !options.out.empty())
    throw UsageProblem{"merge writes --csv, --png, --svg, not --out", kMapUsage};
  return options.merge ? mergeMap(options) : runMap(options, load);
}

std::string mapHelp() {
  return std::string(kMapUsage) +
         "\n"
         "Sweeps a base state over one or two parameters (a joint, the tool's position through\n"
         "the IK, payload mass, slope, heading, speed, acceleration, yaw rate) as the spec FILE\n"
         "says (docs/map-spec.md), evaluates every cell on every core, and writes TOM_max and its\n"
         "axis, the status, sigma, the joint torques against their limits (and the margins on\n"
         "request) of every cell as CSV, and TOM_max as a heat map (PNG, SVG) with the TOM_2,\n"
         "TOM_1 and 0 contours and the base state marked. With --shard I/N it computes only the\n"
         "I-th of N slices into a part; 'merge' joins the parts into the same outputs, byte for\n"
         "byte, and refuses parts of another spec.\n"
         "\n"
         "Options:\n"
         "  --spec FILE          the map spec (JSON; its \"robot\" names the model)\n"
         "  --csv PATH           every cell, one row each\n"
         "  --png PATH, --svg PATH\n"
         "                       the heat map (a curve over one parameter)\n"
         "  --shard I/N          compute slice I of N (0 <= I < N); needs --out\n"
         "  --out PART.jsonl     write the cells as JSON lines, to merge later\n"
         "  --threads N          worker threads (default: one per core)\n"
         "  --quiet              no progress bar (it shows only on a terminal, after 1 s)\n"
         "  -h, --help           show this help\n";
}

std::string batchHelp() {
  return std::string(kBatchUsage) +
         "\n"
         "Simulates every scenario file of LIST (one path per line, relative to LIST's folder;\n"
         "'#' starts a comment) in closed loop, as 'tipover simulate --scenario' does, on every\n"
         "core, and writes each summary as one JSON line after a header line (to --out, or\n"
         "standard output). With --shard I/N only the I-th of N slices of the list; 'merge' joins\n"
         "the parts into what the unsharded run writes, byte for byte (docs/batch.md).\n"
         "\n"
         "Options:\n"
         "  --scenarios LIST     the list of scenario files\n"
         "  --shard I/N          run slice I of N (0 <= I < N)\n"
         "  --out PATH           write the JSON lines there (atomically)\n"
         "  --threads N          worker threads (default: one per core)\n"
         "  --quiet              no progress bar (it shows only on a terminal, after 1 s)\n"
         "  -h, --help           show this help\n";
}

}  // namespace tipover
