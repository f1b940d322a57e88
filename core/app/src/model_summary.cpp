#include "tipover/app/model_summary.hpp"

#include <iomanip>
#include <sstream>

#include "tipover/app/robot.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/position_ik.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {

std::string fixedText(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << (value == 0.0 ? 0.0 : value);
  return out.str();
}

namespace {

// "all 6 state joints", or "8 of 19: torso_lift_joint, …" by name.
std::string stateJointsText(const Model& model, const std::vector<int>& joints) {
  if (joints.size() == static_cast<std::size_t>(model.jointCount()))
    return "all " + std::to_string(joints.size()) + " state joints";
  std::string text = std::to_string(joints.size()) + " of " + std::to_string(model.jointCount());
  for (std::size_t i = 0; i < joints.size(); ++i)
    text += (i == 0 ? ": " : ", ") + model.joints()[static_cast<std::size_t>(joints[i])].name;
  return text;
}

std::vector<SummaryLine> summaryLines(const LoadedRobot& robot) {
  const Model& model = robot.model;
  const MassProperties unloaded = massWithoutPayload(model);
  std::string tools;
  for (const Model::Tool& tool : model.tools()) tools += (tools.empty() ? "" : ", ") + tool.link;
  return {
      {"Robot", model.name()},
      {"URDF", robot.urdfPath},
      {"Profile", robot.profilePath.empty() ? "none" : robot.profilePath},
      {"Mass", fixedText(unloaded.mass, 3) + " kg  (without payload)"},
      {"COM", vectorText(unloaded.com, 4) + " m  (frame M, q = 0, without payload)"},
      {"Platform link", model.platformLink()},
      {"Arm root link", model.armRootLink()},
      {model.toolCount() > 1 ? "Tool links" : "Tool link", tools},
      {"IK joints", stateJointsText(model, toolIkJoints(model, robot.parameters.ikJoints)) +
                        "  (to " + model.toolLink() + ")"},
      {"Avoidance joints", stateJointsText(model, avoidanceJoints(robot.parameters))},
      {"Drive", toString(model.drive())},
      {"Frame M", "xyz " + vectorText(model.platformToM().translation, 4) + " m, rpy " +
                      vectorText(rollPitchYaw(model.platformToM().rotation), 4) + " rad  (in " +
                      model.platformLink() + ")"},
      {"Frame R", "xyz " + vectorText(model.originR(), 4) + " m, rpy " +
                      vectorText(Vec3::Zero().eval(), 4) + " rad  (in frame M)"},
      {"Default payload", fixedText(model.defaultPayload().mass, 3) + " kg at " +
                              vectorText(model.defaultPayload().com, 4) + " m  (in " +
                              model.toolLink() + ")"},
  };
}

}  // namespace

ModelSummary modelSummary(const LoadedRobot& robot) {
  const Model& model = robot.model;
  ModelSummary summary;
  summary.lines = summaryLines(robot);
  for (const JointChain& chain : jointChains(model)) {
    std::string joints;
    for (const int i : chain.joints)
      joints += (joints.empty() ? "" : ", ") + model.joints()[static_cast<std::size_t>(i)].name;
    summary.chains.push_back({chain.name, std::to_string(chain.joints.size()) + " joint" +
                                              (chain.joints.size() == 1 ? "" : "s") + ": " +
                                              joints});
  }
  for (const Wheel& wheel : model.wheels()) {
    summary.contacts.push_back({"wheel " + wheel.link, "r = " + fixedText(wheel.radius, 3) +
                                                           " m, touches at " +
                                                           vectorText(wheel.contact, 3) + " m"});
  }
  for (std::size_t i = 0; i < model.polygon().size(); ++i) {
    const int c = static_cast<int>(i);
    summary.contacts.push_back(
        {"contact " + model.contactName(c), "at " + vectorText(model.polygon()[i], 3) +
                                                " m; axis " + model.axisName(c) + " to the next"});
  }
  summary.detected = robot.detected;
  for (const LoadWarning& warning : robot.warnings)
    summary.warnings.push_back(warning.file + ": " + warning.element + ": " + warning.message);
  return summary;
}

}  // namespace tipover
