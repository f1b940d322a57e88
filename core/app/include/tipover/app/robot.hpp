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

// One of those options as both programs document it: --NAME VALUE, and what it means.
struct RobotOption {
  const char* name;       // "model", "profile", "package-path", "base-plate"
  const char* valueName;  // "PATH|NAME", ...; empty for a flag
  const char* help;       // one sentence, no line breaks
};
// --model, --profile, --package-path (repeatable), --base-plate[=WxD].
[[nodiscard]] const std::vector<RobotOption>& robotOptions();
// Those options as `tipover --help` prints them: aligned, wrapped at 90 columns.
[[nodiscard]] std::string robotOptionsHelp();

// The sides of --base-plate=WxD ("0.6x0.5", metres). Throws std::invalid_argument saying
// what is wrong.
[[nodiscard]] BasePlateRequest parseBasePlateSize(const std::string& text);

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
// The loader's options for that robot. A model the scenario file names that is neither a file
// nor a built-in model is refused with ModelError naming `scenarioFile` and "robot.model".
[[nodiscard]] LoadOptions simulationLoadOptions(const RobotRequest& given,
                                                const ScenarioRobot& named,
                                                const std::string& scenarioFile);

// The robot's initial state file: states/q0-rest.json beside the URDF, or empty when there is
// none (the paper robot ships its q0 there).
[[nodiscard]] std::string initialStateFile(const LoadedRobot& robot);

// A scenario shipped with Tipover Studio (resources/scenarios/<name>, installed to
// share/tipover-studio/resources/scenarios), found beside the built-in models' folder; empty
// when it is not there.
[[nodiscard]] std::string shippedScenarioFile(const std::string& name);
inline constexpr const char* kTeachingPreset = "teaching-braking-downhill.json";

// The initial state: initialStateFile() read for this model, else makeState(model) (every
// joint at 0, at rest). Throws InputError naming the file when it exists but does not fit.
[[nodiscard]] State initialState(const LoadedRobot& robot);

// The state joints grouped by chain, as `tipover model` and the joint panel show them: a chain
// is a run of state joints each hanging (through mimics only) from the one before, which no
// other state joint hangs from; it is named after its first joint. State order within each.
struct JointChain {
  std::string name;
  std::vector<int> joints;  // state joint indices
};
[[nodiscard]] std::vector<JointChain> jointChains(const Model& model);

}  // namespace tipover
