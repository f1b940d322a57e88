// Opening a robot as both programs do: the model options (--model, --profile,
// --package-path, --base-plate) with one meaning, one order to resolve a model name, the
// initial state beside the URDF, and the robot a scenario names.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tipover/core/state.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

// The model options of `tipover` and `tipover-studio`.
struct RobotRequest {
  std::string model;                          // a URDF file or a built-in model's name
  std::string profile;                        // empty: <urdf stem>.profile.json if present
  std::vector<std::string> packagePaths;      // searched for package://PKG/...
  std::optional<BasePlateRequest> basePlate;  // stand a fixed-base arm on a plate
};

// The help text of those options, one per line, as both programs print it.
[[nodiscard]] const char* robotOptionsHelp();

// The URDF a model name means: an existing file first, then a built-in model of that name
// (models/NAME/NAME.urdf). Throws ModelError naming `file` and `key` (the model itself and
// "--model" when `file` is empty) when it is neither.
[[nodiscard]] std::string resolveModel(const std::string& model, const std::string& file = "",
                                       const std::string& key = "--model");

// The loader's options for a request (the model resolved).
[[nodiscard]] LoadOptions loadOptionsFor(const RobotRequest& request);

// Loads the robot a request names. Throws ModelError.
[[nodiscard]] LoadedRobot openRobot(const RobotRequest& request);

// The robot a simulation runs: `given` when it names a model, else the scenario file's
// "robot" (its profile and package paths added to the given ones), else paper-wmm.
[[nodiscard]] RobotRequest simulationRobot(const RobotRequest& given, const ScenarioRobot& named);

// The robot's initial state file: states/q0-rest.json beside the URDF, or empty when there is
// none (the paper robot ships its q0 there).
[[nodiscard]] std::string initialStateFile(const LoadedRobot& robot);

// The initial state: initialStateFile() read for this model, else makeState(model) (every
// joint at 0, at rest). Throws InputError naming the file when it exists but does not fit.
[[nodiscard]] State initialState(const LoadedRobot& robot);

}  // namespace tipover
