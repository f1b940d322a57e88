#include "tipover/app/robot.hpp"

#include <filesystem>
#include <system_error>

#include "tipover/io/json_io.hpp"

namespace tipover {
namespace {

constexpr const char* kDefaultModel = "paper-wmm";

}  // namespace

const char* robotOptionsHelp() {
  return "  --model PATH|NAME    a URDF file or, when no such file exists, the name of a built-in\n"
         "                       model (paper-wmm)\n"
         "  --profile PATH       the robot profile (default: <urdf stem>.profile.json beside\n"
         "                       the URDF, if present)\n"
         "  --package-path DIR   a folder searched for package://PKG/... (as DIR/PKG/...);\n"
         "                       may be repeated\n"
         "  --base-plate[=WxD]   stand a fixed-base arm (no wheels) on a base plate under its\n"
         "                       root link, sized from its geometry, or W x D metres\n";
}

std::string resolveModel(const std::string& model, const std::string& file,
                         const std::string& key) {
  std::error_code ignored;
  if (std::filesystem::exists(model, ignored)) return model;
  std::string builtin = builtinModelUrdf(model);
  if (!builtin.empty()) return builtin;
  if (file.empty()) throw ModelError(model, key, "no such file, and no built-in model of that name");
  throw ModelError(file, key, "'" + model + "': no such file, and no built-in model of that name");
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

}  // namespace tipover
