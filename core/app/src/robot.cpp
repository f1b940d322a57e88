#include "tipover/app/robot.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "tipover/io/json_io.hpp"

namespace tipover {
namespace {

constexpr const char* kDefaultModel = "paper-wmm";

}  // namespace

const std::vector<RobotOption>& robotOptions() {
  static const std::vector<RobotOption> options{
      {"model", "PATH|NAME",
       "a URDF file or, when no such file exists, the name of a built-in model (paper-wmm)"},
      {"profile", "PATH",
       "the robot profile (default: <urdf stem>.profile.json beside the URDF, if present)"},
      {"package-path", "DIR",
       "a folder searched for package://PKG/... (as DIR/PKG/...); may be repeated"},
      {"base-plate", "",
       "stand a fixed-base arm (no wheels) on a base plate under its root link, sized from its "
       "geometry; --base-plate=WxD gives its sides in metres"},
  };
  return options;
}

std::string robotOptionsHelp() {
  constexpr std::size_t kColumn = 23, kWidth = 90;
  std::string text;
  for (const RobotOption& option : robotOptions()) {
    std::string line = std::string("  --") + option.name;
    if (*option.valueName != '\0') line += std::string(" ") + option.valueName;
    if (line.size() + 1 > kColumn) {
      text += line + "\n";
      line.clear();
    }
    line.resize(kColumn, ' ');
    std::istringstream words(option.help);
    std::string word;
    bool first = true;
    while (words >> word) {
      if (!first && line.size() + 1 + word.size() > kWidth) {
        text += line + "\n";
        line = std::string(kColumn, ' ');
        first = true;
      }
      line += (first ? "" : " ") + word;
      first = false;
    }
    text += line + "\n";
  }
  return text;
}

BasePlateRequest parseBasePlateSize(const std::string& text) {
  const char* const problem = "expected WxD, two positive sides in metres (0.6x0.5)";
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw std::invalid_argument(problem);
  const auto side = [problem](const std::string& number) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (error != std::errc() || end != number.data() + number.size() || !std::isfinite(value) ||
        !(value > 0.0))
      throw std::invalid_argument(problem);
    return value;
  };
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::string resolveModel(const std::string& model, const std::string& file,
                         const std::string& key) {
  std::error_code ignored;
  if (std::filesystem::exists(model, ignored)) return model;
  std::string builtin = builtinModelUrdf(model);
  if (!builtin.empty()) return builtin;
  if (file.empty())
    throw ModelError(ErrorKind::UnknownName, model, key,
                     "no such file, and no built-in model of that name");
  throw ModelError(ErrorKind::UnknownName, file, key,
                   "'" + model + "': no such file, and no built-in model of that name");
}

LoadOptions loadOptionsFor(const RobotRequest& request) {
  LoadOptions options;
  options.urdfPath = resolveModel(request.model);
  options.profilePath = request.profile;
  options.packagePaths = request.packagePaths;
  options.basePlate = request.basePlate;
  return options;
}

LoadedRobot openRobot(const RobotRequest& request) { return loadRobot(loadOptionsFor(request)); }

RobotRequest simulationRobot(const RobotRequest& given, const ScenarioRobot& named) {
  if (!given.model.empty()) return given;
  RobotRequest request = given;
  request.model = named.model.empty() ? kDefaultModel : named.model;
  if (request.profile.empty()) request.profile = named.profile;
  request.packagePaths.insert(request.packagePaths.end(), named.packagePaths.begin(),
                              named.packagePaths.end());
  return request;
}

LoadOptions simulationLoadOptions(const RobotRequest& given, const ScenarioRobot& named,
                                  const std::string& scenarioFile) {
  if (given.model.empty() && !named.model.empty())
    (void)resolveModel(named.model, scenarioFile, "robot.model");
  return loadOptionsFor(simulationRobot(given, named));
}

std::string initialStateFile(const LoadedRobot& robot) {
  const std::filesystem::path file =
      std::filesystem::path(robot.urdfPath).parent_path() / "states" / "q0-rest.json";
  std::error_code ignored;
  return std::filesystem::is_regular_file(file, ignored) ? file.string() : std::string();
}

State initialState(const LoadedRobot& robot) {
  const std::string file = initialStateFile(robot);
  return file.empty() ? makeState(robot.model) : readStateFile(robot.model, file);
}

namespace {

// The nearest state joint above tree joint k (through mimics), or −1.
int stateParent(const Model& model, int k) {
  for (int p = model.parent(k); p >= 0; p = model.parent(p)) {
    if (p < model.jointCount()) return p;
  }
  return -1;
}

}  // namespace

std::vector<JointChain> jointChains(const Model& model) {
  const auto n = static_cast<std::size_t>(model.jointCount());
  const auto index = [](int i) { return static_cast<std::size_t>(i); };
  std::vector<int> parent(n), children(n, 0), chainOf(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    parent[i] = stateParent(model, static_cast<int>(i));
    if (parent[i] >= 0) ++children[index(parent[i])];
  }
  std::vector<JointChain> chains;
  for (std::size_t i = 0; i < n; ++i) {
    const int p = parent[i];
    if (p >= 0 && children[index(p)] == 1) {
      chainOf[i] = chainOf[index(p)];
    } else {
      chainOf[i] = static_cast<int>(chains.size());
      chains.push_back({model.joints()[i].name, {}});
    }
    chains[index(chainOf[i])].joints.push_back(static_cast<int>(i));
  }
  return chains;
}

std::string shippedScenarioFile(const std::string& name) {
  // models/paper-wmm/paper-wmm.urdf → models/ → its parent holds resources/.
  const std::string urdf = builtinModelUrdf("paper-wmm");
  if (urdf.empty()) return {};
  const std::filesystem::path file = std::filesystem::path(urdf).parent_path().parent_path() /
                                     ".." / "resources" / "scenarios" / name;
  std::error_code error;
  return std::filesystem::is_regular_file(file, error) ? file.lexically_normal().string() : "";
}

}  // namespace tipover
