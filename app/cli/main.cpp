// tipover: prints a robot model, evaluates one state of it, or simulates it, from the command
// line.
//   tipover model    --model PATH|NAME [--profile PATH] [--package-path DIR]... [--base-plate]
//                    [--json]
//   tipover eval     --model PATH|NAME [...] --state FILE|-|initial
//   tipover margins  --model ... --state FILE|-|initial [--tool-force-direction x,y,z] [--json]
//   tipover simulate (--case N --scheme K [--lambda L] | --scenario FILE|-) [--model ...]
//                    [--csv PATH] [--json]
//   tipover paper    table3 [--json] | fig5a | fig5 | fig6 [--csv PATH]  [--model ...]
//   tipover map      --spec FILE [--csv PATH] [--png PATH] [--svg PATH] [--shard I/N --out PART]
//   tipover batch    --scenarios LIST [--shard I/N] [--out PATH]   (and 'map merge', 'batch merge')
//   tipover report   --model ... (--state FILE|-|initial | --scenario FILE) -o PDF [--page P]
// Exit codes: 0 success, 2 bad usage or an unusable input file, 3 an internal error (a bug:
// any other exception that reaches main, reported with the command line that caused it).
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "exit_status.hpp"
#include "fig5_command.hpp"
#include "figure_csv.hpp"
#include "margins_command.hpp"
#include "model_text.hpp"
#include "report_command.hpp"
#include "suggest_command.hpp"
#include "sweep_commands.hpp"
#include "table3_text.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/io/csv.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/loader/loader.hpp"

namespace {

constexpr std::string_view kMainUsage =
    "Usage: tipover <command> [options]\n"
    "\n"
    "Commands:\n"
    "  model     print the robot: mass and COM without payload, arm joints, frames M and R,\n"
    "            wheels and support polygon\n"
    "  eval      evaluate one state (joints, platform motion, slope, payload, tool wrench)\n"
    "            and print the report as JSON\n"
    "  margins   how far payload, tool force, acceleration, yaw rate and slope may change\n"
    "            before avoidance, stop and tipping\n"
    "  simulate  run one of the paper's cases, or a scenario file, in closed loop with the\n"
    "            tip-over avoidance; print a summary, write every step as CSV\n"
    "  paper     reproduce the paper's Table 3 and the data of its Figs. 5(a) and 6\n"
    "  suggest   the avoidance suggestion for one state, verified against doing nothing\n"
    "  map       stability maps: sweep a state over one or two parameters (CSV, PNG, SVG),\n"
    "            in shards, merged\n"
    "  batch     simulate a list of scenarios, one JSON line each, in shards, merged\n"
    "  report    a PDF report of one state or a scenario's run: the robot, its polygon, the\n"
    "            TOM bars and history, the criteria, the margins, the parameters\n"
    "\n"
    "Run 'tipover <command> --help' for its options.\n";

constexpr std::string_view kModelUsage =
    "Usage: tipover model --model PATH|NAME [--profile PATH] [--package-path DIR]...\n"
    "                     [--base-plate[=WxD]] [--json]\n";
constexpr std::string_view kModelHelp =
    "\n"
    "Prints the robot without payload: mass and COM (frame M, q = 0), platform, arm root\n"
    "and tool links, the arm joints in state order with their limits, frames M and R,\n"
    "wheels, the support polygon (frame M, counterclockwise), what was detected without a\n"
    "profile, warnings, and the initial state file ('eval --state initial') if there is one.\n"
    "\n"
    "Options:\n";
constexpr std::string_view kModelJsonOption =
    "  --json               print one JSON object instead of text\n"
    "  -h, --help           show this help\n";

constexpr std::string_view kEvalUsage =
    "Usage: tipover eval --model PATH|NAME [--profile PATH] [--package-path DIR]...\n"
    "                    [--base-plate[=WxD]] --state FILE|-|initial\n";
constexpr std::string_view kEvalHelp =
    "\n"
    "Evaluates the state in FILE ('-': standard input) and prints one JSON object: mass,\n"
    "COM, the arm's wrench on the platform, the tip-over moment of every support-polygon\n"
    "axis (TOM, TOM_max, delta TOM, sigma), Algorithm 1's status, ZMP, force-angle,\n"
    "moment-height, support forces and traction, and each criterion's verdict.\n"
    "\n"
    "The state file is one JSON object with the optional keys q, qd, qdd, platform\n"
    "(velocity, acceleration), slope_deg, heading_deg, payload and tool_wrench; a key left\n"
    "out is zero, except the payload, which defaults to the profile's. Their units and\n"
    "frames: docs/state-format.md (installed in /usr/share/doc/tipover-studio/).\n"
    "\n"
    "Options:\n";
constexpr std::string_view kEvalStateOption =
    "  --state FILE|-|initial  the state file, '-' for standard input, or 'initial': the\n"
    "                       model's initial state (states/q0-rest.json beside the URDF,\n"
    "                       else every joint at 0, at rest)\n"
    "  -h, --help           show this help\n";

constexpr std::string_view kSimulateUsage =
    "Usage: tipover simulate (--case N --scheme K [--lambda L] | --scenario FILE|-)\n"
    "                        [--model PATH|NAME] [--profile PATH] [--package-path DIR]...\n"
    "                        [--base-plate[=WxD]] [--csv PATH] [--json]\n";
constexpr std::string_view kSimulateHelp =
    "\n"
    "Runs a closed-loop simulation at a fixed step (1 ms for the paper's cases): the arm\n"
    "follows its task, the platform its velocity profile, and Algorithm 1's avoidance adds\n"
    "to them by scheme (1 none, 2 arm adjustment, 3 arm and platform velocity). Prints a\n"
    "summary: duration, steps, |delta TOM|max, TOM_max, sqrt(sum sigma / N) (Table 3's\n"
    "column), the mean of sqrt(sigma), stable (TOM_max < 0 throughout), whether a stop was\n"
    "requested, the time per step.\n"
    "\n"
    "Options:\n"
    "  --case N             the paper's case 1-4 (Section V.A) on the model (default\n"
    "                       paper-wmm): 1 v_x = 0.04 lambda t; 2 v_x = 0.1 m/s on a 5 deg\n"
    "                       slope, the tool on a circle; 3 and 4 v_x = 0.1 m/s, arm at q0\n"
    "  --scheme K           1, 2 or 3 (with --case)\n"
    "  --lambda L           case 1's lambda (default 0.2)\n"
    "  --scenario FILE|-    a scenario file (docs/scenario-format.md); its \"robot\" names\n"
    "                       the model unless --model is given\n"
    "  --csv PATH           write one row per step: t, q1.., qd1.., v_x, v_y, w_z, tom_1..,\n"
    "                       dtom_1.., sigma, sqrt_sigma, support_1.., tau_1.., status\n"
    "  --json               print the summary as one JSON object\n";
constexpr std::string_view kHelpOption = "  -h, --help           show this help\n";

constexpr std::string_view kPaperUsage =
    "Usage: tipover paper table3 [--json] | fig5a | fig5 | fig6 [--csv PATH]\n"
    "                     [--model PATH|NAME] [--profile PATH] [--package-path DIR]...\n";
constexpr std::string_view kPaperHelp =
    "\n"
    "Reproduces Section V.A of the paper on the model (default paper-wmm):\n"
    "  table3   Table 3: |delta TOM|max, TOM_max, sqrt(sum sigma(t_i) / N_t) and stable?\n"
    "           for case 3 scheme 1, case 3 scheme 2 and case 4 scheme 3, ours beside the\n"
    "           paper's (--json: one JSON object)\n"
    "  fig5a    the CSV behind Fig. 5(a): TOM of axis 1 (TOA12) against t for each lambda\n"
    "           of case 1 (default file fig5a.csv)\n"
    "  fig5     the CSV behind Fig. 5(b)-(h): drive torques per wheel, joint torques, q, qd\n"
    "           for case 1 (lambda 0.2) and case 2 schemes 1 and 2 (default file fig5.csv)\n"
    "  fig6     the CSV behind Fig. 6: TOM, delta TOM, support forces, q, qd and\n"
    "           sqrt(sigma) against t for case 3 schemes 1 and 2 and case 4 scheme 3\n"
    "           (default file fig6.csv)\n"
    "\n"
    "Options:\n";

// A mistake on the command line; what() is the problem, the command's usage follows it.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& problem, std::string_view usage)
      : std::runtime_error(problem), usage_(usage) {}
  std::string_view usage() const { return usage_; }

 private:
  std::string_view usage_;
};

struct Options {
  std::string command;
  tipover::RobotRequest robot;
  std::string state;
  std::optional<tipover::Vec3> toolForceDirection;  // margins
  bool json = false;
  bool help = false;
  // simulate
  std::optional<int> caseNumber;
  std::optional<int> scheme;
  std::optional<double> lambda;
  std::string scenario;
  std::string csv;
  // paper
  std::string figure;  // table3, fig5a, fig5, fig6
};

// The value of "--name VALUE" or "--name=VALUE" at args[i], advancing i past it; nothing
// when args[i] is another argument.
std::optional<std::string> optionValue(const std::vector<std::string>& args, std::size_t& i,
                                       const std::string& name, std::string_view usage) {
  const std::string& arg = args[i];
  std::string value;
  if (arg.rfind(name + "=", 0) == 0) {
    value = arg.substr(name.size() + 1);
  } else if (arg == name && i + 1 < args.size()) {
    value = args[++i];
  } else if (arg != name) {
    return std::nullopt;
  }
  if (value.empty()) throw UsageError(name + " needs a value", usage);
  return value;
}

template <typename Number>
Number numberValue(const std::string& text, const std::string& name, std::string_view usage) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw UsageError(name + ": '" + text + "' is not a number", usage);
  return value;
}

// --base-plate (sized from the geometry) or --base-plate=WxD (metres); nothing for another
// argument.
std::optional<tipover::BasePlateRequest> basePlateOption(const std::string& arg,
                                                         std::string_view usage) {
  const std::string name = "--base-plate";
  if (arg == name) return tipover::BasePlateRequest{};
  if (arg.rfind(name + "=", 0) != 0) return std::nullopt;
  try {
    return tipover::parseBasePlateSize(arg.substr(name.size() + 1));
  } catch (const std::invalid_argument& error) {
    throw UsageError(name + ": " + error.what(), usage);
  }
}

std::string_view usageOf(const std::string& command) {
  if (command == "model") return kModelUsage;
  if (command == "eval") return kEvalUsage;
  if (command == "margins") return tipover::kMarginsUsage;
  if (command == "simulate") return kSimulateUsage;
  return kPaperUsage;
}

// The checks of simulate's options once all are read.
void checkSimulateOptions(const Options& options, std::string_view usage) {
  const bool byCase = options.caseNumber || options.scheme || options.lambda;
  if (byCase == !options.scenario.empty())
    throw UsageError("give either --case and --scheme, or --scenario", usage);
  if (byCase && (!options.caseNumber || !options.scheme))
    throw UsageError("--case and --scheme go together", usage);
  if (byCase && (*options.caseNumber < 1 || *options.caseNumber > 4))
    throw UsageError("--case: the paper has cases 1 to 4", usage);
  if (byCase && (*options.scheme < 1 || *options.scheme > 3))
    throw UsageError("--scheme: 1 (arm held), 2 (arm adjustment) or 3 (arm and platform)", usage);
  if (options.lambda && *options.caseNumber != 1)
    throw UsageError("--lambda belongs to case 1", usage);
  if (options.lambda && !std::isfinite(*options.lambda))
    throw UsageError("--lambda: not a finite number", usage);
}

// The checks of paper's options once all are read.
void checkPaperOptions(const Options& options, std::string_view usage) {
  if (options.figure.empty()) throw UsageError("say which: table3, fig5a, fig5 or fig6", usage);
  if (options.figure != "table3" && options.figure != "fig5a" && options.figure != "fig5" &&
      options.figure != "fig6")
    throw UsageError("unknown '" + options.figure + "' (table3, fig5a, fig5 or fig6)", usage);
  if (options.figure == "table3" && !options.csv.empty())
    throw UsageError("table3 prints its table; --csv belongs to the figures", usage);
  if (options.figure != "table3" && options.json)
    throw UsageError("--json belongs to table3", usage);
}

Options parseOptions(const std::vector<std::string>& args) {
  Options options;
  if (args.empty()) throw UsageError("no command given", kMainUsage);
  options.command = args[0];
  if (options.command == "--help" || options.command == "-h") {
    options.help = true;
    return options;
  }
  const bool isModel = options.command == "model";
  const bool isEval = options.command == "eval";
  const bool isSimulate = options.command == "simulate";
  const bool isPaper = options.command == "paper";
  const bool isMargins = options.command == "margins";
  if (!isModel && !isEval && !isSimulate && !isPaper && !isMargins)
    throw UsageError("unknown command '" + options.command + "'", kMainUsage);
  const std::string_view usage = usageOf(options.command);

  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      options.help = true;
    } else if (!isEval && arg == "--json") {
      options.json = true;
    } else if (isPaper && options.figure.empty() && arg.rfind("-", 0) != 0) {
      options.figure = arg;
    } else if (auto model = optionValue(args, i, "--model", usage)) {
      options.robot.model = *model;
    } else if (auto profile = optionValue(args, i, "--profile", usage)) {
      options.robot.profile = *profile;
    } else if (auto packagePath = optionValue(args, i, "--package-path", usage)) {
      options.robot.packagePaths.push_back(*packagePath);
    } else if (auto plate = basePlateOption(arg, usage)) {
      options.robot.basePlate = plate;
    } else if (auto state =
                   isEval || isMargins ? optionValue(args, i, "--state", usage) : std::nullopt) {
      options.state = *state;
    } else if (auto direction = isMargins ? optionValue(args, i, "--tool-force-direction", usage)
                                          : std::nullopt) {
      options.toolForceDirection = tipover::parseDirection(*direction);
      if (!options.toolForceDirection)
        throw UsageError(
            "--tool-force-direction: '" + *direction + "' is not three numbers x,y,z, not all zero",
            usage);
    } else if (auto number = isSimulate ? optionValue(args, i, "--case", usage) : std::nullopt) {
      options.caseNumber = numberValue<int>(*number, "--case", usage);
    } else if (auto scheme = isSimulate ? optionValue(args, i, "--scheme", usage) : std::nullopt) {
      options.scheme = numberValue<int>(*scheme, "--scheme", usage);
    } else if (auto lambda = isSimulate ? optionValue(args, i, "--lambda", usage) : std::nullopt) {
      options.lambda = numberValue<double>(*lambda, "--lambda", usage);
    } else if (auto file = isSimulate ? optionValue(args, i, "--scenario", usage) : std::nullopt) {
      options.scenario = *file;
    } else if (auto csv =
                   isSimulate || isPaper ? optionValue(args, i, "--csv", usage) : std::nullopt) {
      options.csv = *csv;
    } else {
      throw UsageError("unknown argument '" + arg + "'", usage);
    }
  }
  if (options.help) return options;
  if ((isModel || isEval || isMargins) && options.robot.model.empty())
    throw UsageError("--model is required", usage);
  if ((isEval || isMargins) && options.state.empty())
    throw UsageError("--state is required", usage);
  if (isSimulate) checkSimulateOptions(options, usage);
  if (isPaper) checkPaperOptions(options, usage);
  return options;
}

void printHelp(const Options& options) {
  if (options.command == "model") {
    std::cout << kModelUsage << kModelHelp << tipover::robotOptionsHelp() << kModelJsonOption;
  } else if (options.command == "eval") {
    std::cout << kEvalUsage << kEvalHelp << tipover::robotOptionsHelp() << kEvalStateOption;
  } else if (options.command == "margins") {
    std::cout << tipover::kMarginsUsage << tipover::kMarginsHelp << tipover::robotOptionsHelp()
              << tipover::kMarginsOptions;
  } else if (options.command == "simulate") {
    std::cout << kSimulateUsage << kSimulateHelp << tipover::robotOptionsHelp() << kHelpOption;
  } else if (options.command == "paper") {
    std::cout << kPaperUsage << kPaperHelp << tipover::robotOptionsHelp() << kHelpOption;
  } else {
    std::cout << kMainUsage;
  }
}

void printWarnings(const tipover::LoadedRobot& robot) {
  for (const tipover::LoadWarning& warning : robot.warnings) {
    std::cerr << "tipover: warning: " << warning.file << ": " << warning.element << ": "
              << warning.message << "\n";
  }
}

// The model of simulate and paper: --model, else the scenario's robot, else paper-wmm.
tipover::LoadedRobot loadForSimulation(const Options& options,
                                       const tipover::ScenarioRobot& scenarioRobot,
                                       const std::string& scenarioFile) {
  tipover::LoadedRobot robot = tipover::loadRobot(
      tipover::simulationLoadOptions(options.robot, scenarioRobot, scenarioFile));
  printWarnings(robot);
  return robot;
}

tipover::Scenario paperScenario(const tipover::LoadedRobot& robot, int caseNumber,
                                tipover::AvoidanceScheme scheme, double lambda) {
  try {
    return tipover::paperCase(robot.model, robot.parameters, caseNumber, scheme, lambda);
  } catch (const std::invalid_argument& error) {
    throw tipover::ModelError(tipover::ErrorKind::Structure, robot.urdfPath, "arm", error.what());
  }
}

struct TimedSimulation {
  tipover::Simulation simulation;
  double secondsPerStep = 0.0;
};

TimedSimulation runTimed(const tipover::Model& model, const tipover::Scenario& scenario) {
  const auto start = std::chrono::steady_clock::now();
  TimedSimulation timed{tipover::simulate(model, scenario)};
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  timed.secondsPerStep = elapsed.count() / std::max(1, timed.simulation.summary.steps);
  return timed;
}

std::string yesNo(bool value) { return value ? "yes" : "no"; }

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string summaryText(const tipover::Scenario& scenario,
                        const tipover::SimulationSummary& summary, double secondsPerStep) {
  std::string text = scenario.name + "\n";
  text += "  duration          " + fixed(summary.duration, 3) + " s, " +
          std::to_string(summary.steps) + " steps\n";
  text += "  |delta TOM|max    " + fixed(summary.maxAbsDeltaTom, 2) + " N·m\n";
  text += "  TOM_max           " + fixed(summary.tomMax, 2) + " N·m\n";
  text += "  sqrt(mean sigma)  " + fixed(summary.rmsSqrtSigma, 2) + " N·m\n";
  text += "  mean sqrt(sigma)  " + fixed(summary.meanSqrtSigma, 2) + " N·m\n";
  text += "  stable            " + yesNo(summary.stable) + "\n";
  text += "  stop requested    " + yesNo(summary.stopRequested) + "\n";
  if (scenario.arm.kind == tipover::ArmTaskKind::ToolPath)
    text += "  max tool error    " + fixed(summary.maxToolError * 1000.0, 4) + " mm\n";
  text += "  time per step     " + fixed(secondsPerStep * 1e6, 2) + " µs\n";
  return text;
}

int runSimulate(const Options& options) {
  tipover::ScenarioRobot scenarioRobot;
  std::string text;
  const std::string fileName = options.scenario == "-" ? "<stdin>" : options.scenario;
  if (!options.scenario.empty()) {
    text = tipover::readInputFile(options.scenario);
    scenarioRobot = tipover::parseScenarioRobot(text, fileName);
  }
  const tipover::LoadedRobot robot = loadForSimulation(options, scenarioRobot, fileName);
  const tipover::Scenario scenario =
      options.scenario.empty()
          ? paperScenario(robot, *options.caseNumber,
                          static_cast<tipover::AvoidanceScheme>(*options.scheme),
                          options.lambda.value_or(tipover::kPaperCase1DefaultLambda))
          : tipover::parseScenarioJson(robot.model, robot.parameters, text, fileName);
  const TimedSimulation run = runTimed(robot.model, scenario);
  tipover::requireFiniteSummary(run.simulation.summary, fileName.empty() ? "--case" : fileName);
  if (!options.csv.empty()) {
    tipover::writeFileAtomically(options.csv,
                                 tipover::simulationCsv(robot.model, run.simulation.history));
  }
  std::cout << (options.json ? tipover::simulationSummaryJson(scenario, run.simulation.summary,
                                                              run.secondsPerStep)
                             : summaryText(scenario, run.simulation.summary, run.secondsPerStep));
  return 0;
}

int runTable3(const tipover::LoadedRobot& robot, bool json) {
  std::vector<tipover::Table3Comparison> rows;
  for (const tipover::PaperTable3Row& paper : tipover::paperTable3()) {
    const tipover::Scenario scenario = paperScenario(robot, paper.caseNumber, paper.scheme, 0.0);
    rows.push_back({paper, tipover::simulate(robot.model, scenario).summary});
  }
  const double fittedArmX = robot.model.originR().x();
  std::cout << (json ? tipover::table3Json(rows, fittedArmX)
                     : tipover::table3Text(rows, fittedArmX));
  return 0;
}

int runFigure(const tipover::LoadedRobot& robot, const Options& options) {
  std::vector<tipover::FigureRun> runs;
  const bool fig5a = options.figure == "fig5a";
  if (fig5a) {
    for (double lambda : tipover::kPaperCase1Lambdas) {
      const tipover::Scenario scenario =
          paperScenario(robot, 1, tipover::AvoidanceScheme::None, lambda);
      runs.push_back({"tom_1_lambda_" + tipover::shortestNumber(lambda),
                      tipover::simulate(robot.model, scenario)});
    }
  } else {
    for (const tipover::PaperTable3Row& row : tipover::paperTable3()) {
      const tipover::Scenario scenario = paperScenario(robot, row.caseNumber, row.scheme, 0.0);
      runs.push_back({"case" + std::to_string(row.caseNumber) + "_scheme" +
                          std::to_string(static_cast<int>(row.scheme)) + "_",
                      tipover::simulate(robot.model, scenario)});
    }
  }
  const std::string path = options.csv.empty() ? options.figure + ".csv" : options.csv;
  tipover::writeFileAtomically(path, figureCsv(robot.model, runs, !fig5a));
  std::cout << "wrote " << path << ": " << runs.front().simulation.history.samples() << " rows\n";
  return 0;
}

int runFig5(const tipover::LoadedRobot& robot, const Options& options) {
  const auto scenarioOf = [&](int caseNumber, tipover::AvoidanceScheme scheme) {
    return paperScenario(robot, caseNumber, scheme, tipover::kPaperCase1DefaultLambda);
  };
  const std::string path = options.csv.empty() ? "fig5.csv" : options.csv;
  std::cout << tipover::writeFig5(robot.model, scenarioOf, path);
  return 0;
}

int runPaper(const Options& options) {
  const tipover::LoadedRobot robot = loadForSimulation(options, {}, "");
  if (options.figure == "fig5") return runFig5(robot, options);
  return options.figure == "table3" ? runTable3(robot, options.json) : runFigure(robot, options);
}

int runModel(const Options& options) {
  const tipover::LoadedRobot robot = tipover::openRobot(options.robot);
  const std::string initial = tipover::initialStateFile(robot);
  if (options.json) {
    std::cout << tipover::modelJson(robot, initial);
  } else {
    std::cout << tipover::modelText(robot);
    if (!initial.empty()) std::cout << "initial state: " << initial << " (eval --state initial)\n";
  }
  return 0;
}

// --state FILE|-|initial.
tipover::State stateOf(const tipover::LoadedRobot& robot, const Options& options) {
  return options.state == "initial" ? tipover::initialState(robot)
                                    : tipover::readStateFile(robot.model, options.state);
}

int runEval(const Options& options) {
  const tipover::LoadedRobot robot = tipover::openRobot(options.robot);
  printWarnings(robot);
  const tipover::State state = stateOf(robot, options);
  tipover::Workspace workspace = tipover::makeWorkspace(robot.model);
  const tipover::Report& report =
      tipover::evaluate(robot.model, robot.parameters, state, workspace);
  tipover::requireFiniteReport(report, options.state == "-" ? "<stdin>" : options.state);
  std::cout << tipover::reportJson(robot.model, report,
                                   tipover::criteriaVerdicts(robot.model, report));
  return 0;
}

int runMargins(const Options& options) {
  const tipover::LoadedRobot robot = tipover::openRobot(options.robot);
  printWarnings(robot);
  const tipover::State state = stateOf(robot, options);
  std::cout << tipover::marginsOutput(robot.model, robot.parameters, state,
                                      options.toolForceDirection, options.json);
  return 0;
}

}  // namespace

// map and batch parse their own options (sweep_commands.hpp).
int runSweepCommand(const std::vector<std::string>& args) {
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const bool isMap = args[0] == "map";
  for (const std::string& arg : rest) {
    if (arg != "--help" && arg != "-h") continue;
    std::cout << (isMap ? tipover::mapHelp() : tipover::batchHelp());
    return 0;
  }
  const tipover::RobotLoader load = [](const tipover::ScenarioRobot& named,
                                       const std::string& file) {
    return loadForSimulation(Options{}, named, file);
  };
  try {
    return isMap ? tipover::runMapCommand(rest, load) : tipover::runBatchCommand(rest, load);
  } catch (const tipover::UsageProblem& problem) {
    throw UsageError(problem.problem, problem.usage);
  }
}

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "suggest")
      return tipover::runSuggest({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "report")
      return tipover::runReport({args.begin() + 1, args.end()});
    if (!args.empty() && (args[0] == "map" || args[0] == "batch")) return runSweepCommand(args);
    const Options options = parseOptions(args);
    if (options.help) {
      printHelp(options);
      return 0;
    }
    if (options.command == "model") return runModel(options);
    if (options.command == "eval") return runEval(options);
    if (options.command == "margins") return runMargins(options);
    if (options.command == "simulate") return runSimulate(options);
    return runPaper(options);
  } catch (const UsageError& error) {
    std::cerr << "tipover: " << error.what() << "\n" << error.usage();
    if (error.usage() != kMainUsage) std::cerr << "Run with --help for details.\n";
    return tipover::kExitBadInput;
  } catch (...) {
    return tipover::reportFailure(argc, argv);
  }
}
