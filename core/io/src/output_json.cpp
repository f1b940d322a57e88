#include <algorithm>
#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>

#include "readable_json.hpp"
#include "tipover/core/position_ik.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {

namespace {

template <typename Derived>
Json array(const Eigen::MatrixBase<Derived>& vector) {
  Json result = Json::array();
  for (Eigen::Index i = 0; i < vector.size(); ++i) result.push_back(vector[i]);
  return result;
}

Json array(const std::vector<double>& values) { return Json(values); }

// JSON has no infinity: an unbounded limit is written as null.
Json limit(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json pose(const Vec3& xyz, const Vec3& rpy) { return {{"xyz", array(xyz)}, {"rpy", array(rpy)}}; }

Json joint(const ArmJoint& joint) {
  return {{"name", joint.name},
          {"type", joint.type == JointType::Revolute ? "revolute" : "prismatic"},
          {"lower", limit(joint.lowerLimit)},
          {"upper", limit(joint.upperLimit)},
          {"velocity", limit(joint.velocityLimit)},
          {"effort", limit(joint.effortLimit)}};
}

// Each arm joint's torque (N·m) or force (N) with its effort limit and |τ| / limit.
Json jointTorques(const Model& model, const Report& report) {
  Json result = Json::array();
  for (std::size_t i = 0; i < std::min(model.joints().size(), report.jointTorque.size()); ++i) {
    const ArmJoint& joint = model.joints()[i];
    const double torque = report.jointTorque[i];
    result.push_back(
        {{"name", joint.name},
         {"torque", torque},
         {"limit", limit(joint.effortLimit)},
         {"ratio", hasEffortLimit(joint) ? Json(effortRatio(joint, torque)) : Json(nullptr)}});
  }
  return result;
}

Json perAxis(const std::vector<double>& values, double measure) {
  return {{"per_axis", array(values)}, {"measure", measure}};
}

// A number, string, boolean or null; a negative zero is written as 0.0.
std::string scalar(const Json& value) {
  if (value.is_number_float() && value.get<double>() == 0.0) return "0.0";
  return value.dump();
}

// One line for an array without objects: [1, 2, 3], [[x, y], [x, y]].
std::string inlineArray(const Json& value) {
  if (!value.is_array()) return scalar(value);
  std::string text = "[";
  for (std::size_t i = 0; i < value.size(); ++i)
    text += (i > 0 ? ", " : "") + inlineArray(value[i]);
  return text + "]";
}

bool holdsObject(const Json& value) {
  if (value.is_object()) return true;
  if (!value.is_array()) return false;
  for (const Json& element : value) {
    if (holdsObject(element)) return true;
  }
  return false;
}

// Indented like dump(2), but an array that holds no object and fits in the line (which
// has `column` characters before the value) stays on one.
void writeReadable(const Json& value, std::size_t indent, std::size_t column, std::string& out) {
  constexpr std::size_t kLineWidth = 100;
  if (!value.is_structured() || value.empty()) {
    out += value.is_array() ? "[]" : value.is_object() ? "{}" : scalar(value);
    return;
  }
  if (value.is_array() && !holdsObject(value)) {
    const std::string line = inlineArray(value);
    if (column + line.size() + 1 <= kLineWidth) {  // + 1: the comma that may follow
      out += line;
      return;
    }
  }
  const std::string inner(indent + 2, ' ');
  out += value.is_object() ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = value.begin(); it != value.end(); ++it, ++i) {
    std::string start = inner;
    if (value.is_object()) start += Json(it.key()).dump() + ": ";
    out += start;
    writeReadable(*it, indent + 2, start.size(), out);
    out += i + 1 < value.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + (value.is_object() ? "}" : "]");
}

}  // namespace

std::string readableJson(const Json& value) {
  std::string out;
  writeReadable(value, 0, 0, out);
  return out + "\n";
}

MassProperties massWithoutPayload(const Model& model) {
  State state = makeState(model);
  state.q.setZero();
  state.payload = Payload{};
  Workspace workspace = makeWorkspace(model);
  const Report& report = evaluate(model, defaultParameters(model), state, workspace);
  return {report.mass, report.com};
}

Vec3 rollPitchYaw(const Mat3& rotation) {
  const Mat3& r = rotation;
  const double cosPitch = std::hypot(r(0, 0), r(1, 0));
  const double pitch = std::atan2(-r(2, 0), cosPitch);
  constexpr double kGimbalLock = 1e-12;
  // Pitch at ±90°: roll and yaw turn about the same axis; put it all in roll.
  if (cosPitch < kGimbalLock) return {std::atan2(-r(1, 2), r(1, 1)), pitch, 0.0};
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::string modelJson(const LoadedRobot& robot, const std::string& initialState) {
  const Model& model = robot.model;
  const MassProperties unloaded = massWithoutPayload(model);

  // Tree joint k's name: state joints, then mimics.
  const auto treeJointName = [&](int k) -> const std::string& {
    const int n = model.jointCount();
    return k < n ? model.joints()[static_cast<std::size_t>(k)].name
                 : model.mimics()[static_cast<std::size_t>(k - n)].joint.name;
  };
  const auto hangsFrom = [&](int k) {
    return model.parent(k) < 0 ? Json(nullptr) : Json(treeJointName(model.parent(k)));
  };
  Json joints = Json::array();
  for (int i = 0; i < model.jointCount(); ++i) {
    joints.push_back(joint(model.joints()[static_cast<std::size_t>(i)]));
    joints.back()["hangs_from"] = hangsFrom(i);
  }
  Json mimics = Json::array();
  for (std::size_t m = 0; m < model.mimics().size(); ++m) {
    const MimicJoint& mimic = model.mimics()[m];
    mimics.push_back({{"name", mimic.joint.name},
                      {"follows", model.joints()[static_cast<std::size_t>(mimic.leader)].name},
                      {"multiplier", mimic.multiplier},
                      {"offset", mimic.offset},
                      {"hangs_from", hangsFrom(model.jointCount() + static_cast<int>(m))}});
  }
  Json wheels = Json::array();
  for (const Wheel& wheel : model.wheels()) {
    wheels.push_back(
        {{"link", wheel.link}, {"radius", wheel.radius}, {"contact", array(wheel.contact)}});
  }
  Json polygon = Json::array();
  for (const Vec2& vertex : model.polygon()) polygon.push_back(array(vertex));
  Json warnings = Json::array();
  for (const LoadWarning& warning : robot.warnings) {
    warnings.push_back(
        {{"file", warning.file}, {"element", warning.element}, {"message", warning.message}});
  }

  Json contactNames = Json::array();
  for (int i = 0; i < model.axisCount(); ++i) contactNames.push_back(model.contactName(i));

  Json tools = Json::array();
  for (const Model::Tool& tool : model.tools()) tools.push_back(tool.link);
  const auto names = [&](const std::vector<int>& stateJoints) {
    Json list = Json::array();
    for (const int i : stateJoints)
      list.push_back(model.joints()[static_cast<std::size_t>(i)].name);
    return list;
  };
  const Json result = {
      {"mass", unloaded.mass},
      {"com", array(unloaded.com)},
      {"platform_link", model.platformLink()},
      {"arm_root_link", model.armRootLink()},
      {"joints", joints},
      {"mimics", mimics},
      {"tool_link", model.toolLink()},
      {"tools", tools},
      {"ik_joints", names(toolIkJoints(model, robot.parameters.ikJoints))},
      {"avoidance_joints", names(avoidanceJoints(robot.parameters))},
      {"frame_M",
       pose(model.platformToM().translation, rollPitchYaw(model.platformToM().rotation))},
      {"frame_R", pose(model.originR(), Vec3::Zero())},  // R is parallel to M (Eq. 1)
      {"drive", toString(model.drive())},
      {"wheels", wheels},
      {"polygon", polygon},
      {"contact_names", contactNames},
      {"detected", robot.detected},
      {"warnings", warnings},
      {"initial_state", initialState.empty() ? Json(nullptr) : Json(initialState)},
  };
  return readableJson(result);
}

const char* toString(VerdictLevel level) {
  switch (level) {
    case VerdictLevel::Good:
      return "good";
    case VerdictLevel::Caution:
      return "caution";
    case VerdictLevel::Bad:
      return "bad";
    case VerdictLevel::Undefined:
      return "undefined";
  }
  return "undefined";
}

std::string reportJson(const Model& model, const Report& report,
                       const std::vector<CriterionVerdict>& verdicts) {
  Json axes = Json::array();
  Json axisNames = Json::array();
  const std::size_t n = model.polygon().size();
  for (std::size_t i = 0; i < n; ++i) {
    axes.push_back({array(model.polygon()[i]), array(model.polygon()[(i + 1) % n])});
    axisNames.push_back(model.axisName(static_cast<int>(i)));
  }

  Json result = {
      {"mass", report.mass},
      {"com", array(report.com)},
      {"base_wrench", {{"force", array(report.baseForce)}, {"moment", array(report.baseMoment)}}},
      {"axes", axes},
      {"axis_names", axisNames},
      {"tom", array(report.tom)},
      {"tom_max", report.tomMax},
      {"tom_max_axis", report.tomMaxAxis},
      {"delta_tom", array(report.deltaTom)},
      {"sigma", report.sigma},
      {"status", toString(report.status)},
      {"status_reason", toString(report.reason)},
      {"zmp", array(report.zmp)},
      {"force_angle", perAxis(report.forceAngle, report.forceAngleMeasure)},
      {"mhs", perAxis(report.momentHeight, report.momentHeightMeasure)},
      {"support_forces", array(report.supportForces)},
      {"traction_ok", report.tractionOk},
      {"zmp_distance", array(report.zmpDistance)},
      {"traction_force", array(report.tractionForce)},
      {"normal_force", report.normalForce},
      {"tom_opt", array(report.tomOpt)},
      {"joint_torques", jointTorques(model, report)},
  };
  if (!verdicts.empty()) {
    Json list = Json::array();
    for (const CriterionVerdict& v : verdicts) {
      list.push_back(
          {{"criterion", v.criterion}, {"verdict", v.verdict}, {"level", toString(v.level)}});
    }
    result["verdicts"] = list;
  }
  return readableJson(result);
}

}  // namespace tipover
