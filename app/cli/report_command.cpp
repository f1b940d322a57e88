#include "report_command.hpp"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "tipover/app/report_content.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/io/file_io.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/picture/report_pdf.hpp"

namespace tipover {
namespace {

constexpr std::string_view kReportHelp =
    "\n"
    "Writes a PDF report of one state, offscreen (no display needed): a perspective view of\n"
    "the robot over its support polygon, the polygon from above with the COM and the ZMP,\n"
    "the tip-over moment of every axis as bars against TOM_2, TOM_1 and 0, and, for a\n"
    "scenario, the TOM of each axis and sqrt(sigma) against time; then the tables: TOM,\n"
    "TOM_opt and delta TOM per axis, TOM_max, sigma and Algorithm 1's status, the criteria's\n"
    "verdicts, the margins in words (as 'tipover margins'), the arm joints, the state, the\n"
    "model's parameters; the software's version and the date. The numbers are those\n"
    "'tipover eval' prints, rounded to two decimals.\n"
    "\n"
    "With --scenario the run is simulated (as 'tipover simulate --scenario') and the report\n"
    "is of its instant with the largest TOM_max, marked on the history.\n"
    "\n"
    "Options:\n"
    "  --model PATH|NAME    the robot (a URDF, or a built-in name such as paper-wmm);\n"
    "                       with --scenario, default: the robot the scenario names\n"
    "  --profile PATH       the robot profile (default: the one beside the URDF)\n"
    "  --package-path DIR   where package:// URIs are looked up (repeatable)\n"
    "  --state FILE|-|initial  the state file (see 'tipover eval --help')\n"
    "  --scenario FILE      a scenario file (docs/scenario-format.md)\n"
    "  -o, --output PATH    the PDF to write\n"
    "  --page a4|letter     the page size (default a4)\n"
    "  -h, --help           show this help\n";

[[noreturn]] void bad(const std::string& key, const std::string& problem) {
  throw InputError(ErrorKind::OutOfRange, "command line", key, problem);
}

struct ReportOptions {
  RobotRequest robot;
  std::string state, scenario, output;
  ReportPage page = ReportPage::A4;
  bool help = false;
};

ReportPage pageOf(const std::string& text) {
  if (text == "a4" || text == "A4") return ReportPage::A4;
  if (text == "letter" || text == "Letter") return ReportPage::Letter;
  bad("--page", "'" + text + "': a4 or letter");
}

ReportOptions parse(const std::vector<std::string>& args) {
  ReportOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= args.size() || args[i + 1].empty()) bad(arg, "needs a value");
      return args[++i];
    };
    if (arg == "--help" || arg == "-h")
      o.help = true;
    else if (arg == "--model")
      o.robot.model = value();
    else if (arg == "--profile")
      o.robot.profile = value();
    else if (arg == "--package-path")
      o.robot.packagePaths.push_back(value());
    else if (arg == "--state")
      o.state = value();
    else if (arg == "--scenario")
      o.scenario = value();
    else if (arg == "-o" || arg == "--output")
      o.output = value();
    else if (arg == "--page")
      o.page = pageOf(value());
    else
      bad(arg, "unknown argument (see 'tipover report --help')");
  }
  if (o.help) return o;
  if (o.state.empty() == o.scenario.empty()) bad("--state", "give either --state or --scenario");
  if (!o.state.empty() && o.robot.model.empty()) bad("--model", "is required with --state");
  if (o.output.empty()) bad("-o", "the PDF to write is required");
  return o;
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

void printWarnings(const LoadedRobot& robot) {
  for (const LoadWarning& warning : robot.warnings)
    std::cerr << "tipover: warning: " << warning.file << ": " << warning.element << ": "
              << warning.message << "\n";
}

// Evaluates `state` and writes the report of it.
void writeReport(const ReportOptions& o, const LoadedRobot& robot, const Parameters& parameters,
                 const State& state, ReportSource source, const SimulationHistory* history,
                 double markTime) {
  Workspace workspace = makeWorkspace(robot.model);
  const Report& report = evaluate(robot.model, parameters, state, workspace);
  requireFiniteReport(report, o.scenario.empty() ? o.state : o.scenario);
  computeBodyPoses(robot.model, state, workspace);
  source.version = TIPOVER_VERSION;
  source.date = today();
  const ReportContent content = reportContent(robot, parameters, state, report, source);
  const ReportInput input{robot, parameters, state, workspace, content, history, markTime, o.page};
  writeFileAtomically(o.output, reportPdf(input));
  std::cout << "wrote " << o.output << ": " << content.title << ", TOM_max "
            << reportNumber(report.tomMax) << " N·m on " << robot.model.axisName(report.tomMaxAxis)
            << "\n";
}

int reportState(const ReportOptions& o) {
  const LoadedRobot robot = openRobot(o.robot);
  printWarnings(robot);
  const bool initial = o.state == "initial";
  const State state = initial ? initialState(robot) : readStateFile(robot.model, o.state);
  const std::string name =
      o.state == "-" ? "standard input" : std::filesystem::path(o.state).filename().string();
  writeReport(o, robot, robot.parameters, state,
              {initial ? "the model's initial state" : "state file " + name, "", ""}, nullptr, 0.0);
  return 0;
}

int reportScenario(const ReportOptions& o) {
  const std::string text = readInputFile(o.scenario);
  const ScenarioRobot named = parseScenarioRobot(text, o.scenario);
  const LoadedRobot robot = loadRobot(simulationLoadOptions(o.robot, named, o.scenario));
  printWarnings(robot);
  const Scenario scenario = parseScenarioJson(robot.model, robot.parameters, text, o.scenario);
  const Simulation run = simulate(robot.model, scenario);
  requireFiniteSummary(run.summary, o.scenario);
  const std::vector<double>& tomMax = run.history.tomMax;
  const int riskiest =
      static_cast<int>(std::max_element(tomMax.begin(), tomMax.end()) - tomMax.begin());
  const double t = run.history.time[static_cast<std::size_t>(riskiest)];
  const std::string source = "scenario " + std::filesystem::path(o.scenario).filename().string() +
                             " (" + scenario.name + ") at t = " + reportNumber(t, 3) + " s of " +
                             reportNumber(run.summary.duration, 3) + " s: the largest TOM_max";
  writeReport(o, robot, scenario.parameters, recordedState(scenario, run.history, riskiest),
              {source, "", ""}, &run.history, t);
  return 0;
}

}  // namespace

int runReport(const std::vector<std::string>& args) {
  const ReportOptions o = parse(args);
  if (o.help) {
    std::cout << kReportUsage << kReportHelp;
    return 0;
  }
  return o.scenario.empty() ? reportState(o) : reportScenario(o);
}

}  // namespace tipover
