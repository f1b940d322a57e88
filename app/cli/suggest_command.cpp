#include "suggest_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "tipover/app/recovery_words.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/core/avoidance.hpp"
#include "tipover/core/recovery.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/suggestion_json.hpp"

namespace tipover {
namespace {

constexpr std::string_view kSuggestHelp =
    "\n"
    "For the state in FILE ('-': standard input), Algorithm 1's verdict and its suggestion as a\n"
    "verified plan: the commanded joint rates and platform velocity for the next period, the\n"
    "state one period on (next_state, a state file 'tipover eval' reads and that gives the\n"
    "predicted numbers), the same period holding the current command (next_state_without),\n"
    "σ and TOM_max predicted for both and, with --horizon, the highest TOM_max along it. The\n"
    "step is shortened until it is no worse than doing nothing (docs/theory.md, \"The verified\n"
    "plan\").\n"
    "\n"
    "Options:\n"
    "  --state FILE|-   the state file (see 'tipover eval --help')\n"
    "  --scheme K       1 (arm held), 2 (arm adjustment), 3 (arm and platform; the default)\n"
    "  --horizon S      look-ahead in seconds, > 0 (default 0.2)\n"
    "  --sequential     scheme 3 as Algorithm 1 reads literally: the platform only once the\n"
    "                   arm is optimal\n"
    "  --json           print one JSON object\n"
    "  -h, --help       show this help\n";

constexpr double kDefaultHorizon = 0.2;  // s

[[noreturn]] void bad(const std::string& key, const std::string& problem) {
  throw InputError(ErrorKind::OutOfRange, "command line", key, problem);
}

struct SuggestOptions {
  std::string model, profile, state;
  std::vector<std::string> packagePaths;
  std::optional<int> scheme;
  double horizon = kDefaultHorizon;
  bool sequential = false;
  bool json = false;
  bool help = false;
};

double number(const std::string& text, const std::string& key) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    bad(key, "'" + text + "' is not a number");
  return value;
}

// 1, 2 or 3, written as an integer.
int scheme(const std::string& text) {
  const double value = number(text, "--scheme");
  if (value != 1.0 && value != 2.0 && value != 3.0)
    bad("--scheme", "'" + text + "': 1 (arm held), 2 (arm adjustment) or 3 (arm and platform)");
  return static_cast<int>(value);
}

SuggestOptions parse(const std::vector<std::string>& args) {
  SuggestOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) bad(arg, "needs a value");
      return args[++i];
    };
    if (arg == "--help" || arg == "-h")
      o.help = true;
    else if (arg == "--json")
      o.json = true;
    else if (arg == "--sequential")
      o.sequential = true;
    else if (arg == "--model")
      o.model = value();
    else if (arg == "--profile")
      o.profile = value();
    else if (arg == "--package-path")
      o.packagePaths.push_back(value());
    else if (arg == "--state")
      o.state = value();
    else if (arg == "--scheme")
      o.scheme = scheme(value());
    else if (arg == "--horizon")
      o.horizon = number(value(), "--horizon");
    else
      bad(arg, "unknown argument");
  }
  if (o.help) return o;
  if (o.model.empty()) bad("--model", "is required");
  if (o.state.empty()) bad("--state", "is required");
  if (!(std::isfinite(o.horizon) && o.horizon > 0.0))
    bad("--horizon", "must be a finite number > 0");
  return o;
}

// The plan keeps ξ within [ξ_min, ξ_max] (the profile's platform velocity limits): a state
// already outside them is bad input, not a state to plan from.
void requirePlatformWithinLimits(const std::string& file, const State& state,
                                 const Parameters& parameters) {
  for (int k = 0; k < 3; ++k) {
    const double v = state.platform.velocity[k];
    if (v < parameters.platformVelocityMin[k] || v > parameters.platformVelocityMax[k]) {
      throw InputError(ErrorKind::OutOfRange, file == "-" ? "<stdin>" : file,
                       "platform.velocity[" + std::to_string(k) + "]",
                       std::to_string(v) + " is outside the platform velocity limits [" +
                           std::to_string(parameters.platformVelocityMin[k]) + ", " +
                           std::to_string(parameters.platformVelocityMax[k]) + "]");
    }
  }
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string vectorText(const Eigen::VectorXd& values, int decimals) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + fixed(values[i], decimals);
  return "[" + text + "]";
}

std::string suggestionText(const Parameters& parameters, const AvoidanceWorkspace& ws) {
  const Suggestion& s = ws.suggestion;
  std::string text;
  text +=
      "status          " + std::string(toString(s.status)) + ": " + toString(s.statusReason) + "\n";
  text += "action          " + std::string(toString(s.action)) + ": " + toString(s.reason) + "\n";
  text += "step scale      " + fixed(s.stepScale, 6) + " of the Eq. 36 step\n";
  text += "joint rates     " + vectorText(ws.next.qd, 5) + " (change " +
          vectorText(s.jointRates, 5) + ")\n";
  text += "platform        " + vectorText(ws.next.platform.velocity, 5) + " (change " +
          vectorText(s.platformVelocityChange, 5) + ")\n";
  text += "now             sigma " + fixed(s.sigma, 3) + " N²·m², TOM_max " + fixed(s.tomMax, 3) +
          " N·m\n";
  text += "next period     sigma " + fixed(s.expectedSigma, 3) + ", TOM_max " +
          fixed(s.expectedTomMax, 3) + " (without: " + fixed(s.withoutSigma, 3) + ", " +
          fixed(s.withoutTomMax, 3) + ")\n";
  text += "over " + fixed(parameters.horizon, 3) + " s    highest TOM_max " +
          fixed(s.horizonTomMax, 3) + " (without: " + fixed(s.horizonTomMaxWithout, 3) + ")\n";
  return text;
}

// At stop: the recovery, or plainly that nothing within the limits prevents tipping.
std::string recoveryText(const RecoveryPlan& plan) {
  if (!plan.needed) return "";
  const RecoveryWords words = recoveryWords(plan);
  return "recovery        " + words.outcome + "\n  platform      " + words.platform +
         "\n  arm           " + words.arm + "\n";
}

}  // namespace

int runSuggest(const std::vector<std::string>& args) {
  const SuggestOptions o = parse(args);
  if (o.help) {
    std::cout << kSuggestUsage << kSuggestHelp;
    return 0;
  }
  RobotRequest request;
  request.model = o.model;
  request.profile = o.profile;
  request.packagePaths = o.packagePaths;
  const LoadedRobot robot = openRobot(request);
  const State state = readStateFile(robot.model, o.state);
  Parameters parameters = robot.parameters;
  requirePlatformWithinLimits(o.state, state, parameters);
  if (o.scheme) parameters.scheme = static_cast<AvoidanceScheme>(*o.scheme);
  parameters.sequential = o.sequential;
  parameters.horizon = o.horizon;
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(robot.model);
  suggestAvoidance(robot.model, parameters, state, ws);
  requireFiniteSuggestion(ws.suggestion, o.state == "-" ? "<stdin>" : o.state);
  RecoveryWorkspace recovery = makeRecoveryWorkspace(robot.model);
  const RecoveryPlan& plan = planRecovery(robot.model, parameters, state, recovery);
  State reached = makeState(robot.model);
  if (plan.needed) recoveryStateAt(robot.model, parameters, state, plan, plan.time, reached);
  std::cout << (o.json ? suggestionJson(parameters, ws, plan, reached)
                       : suggestionText(parameters, ws) + recoveryText(plan));
  return 0;
}

}  // namespace tipover
