#include "tipover/io/scenario_json.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <iterator>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include "strict_json.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;
using strict_json::describe;
using strict_json::Json;

// Reads the scenario object, naming the file and the key in every complaint.
class ScenarioReader : strict_json::Reader {
 public:
  ScenarioReader(const Model& model, const Parameters& parameters, std::string fileName)
      : Reader(std::move(fileName)), model_(model), parameters_(parameters) {}

  Scenario read(const Json& root) const {
    requireObject(root, "");
    rejectUnknownKeys(root, "",
                      {"robot", "name", "duration", "time_step", "initial", "platform", "arm",
                       "scheme", "avoidance", "gains", "margins", "rolling_friction"});
    Scenario scenario;
    // The robot's parameters, run under scheme 1 unless the file says otherwise.
    Parameters& run = scenario.parameters;
    run = parameters_;
    run.scheme = AvoidanceScheme::None;
    scenario.name = find(root, "name") ? string(*find(root, "name"), "name") : fileName_;
    if (const Json* v = find(root, "duration")) scenario.duration = number(*v, "duration");
    if (const Json* v = find(root, "time_step")) run.period = number(*v, "time_step");
    scenario.initial = initialState(root);
    if (const Json* v = find(root, "platform")) scenario.platform = platform(*v);
    if (const Json* v = find(root, "arm")) scenario.arm = arm(*v, scenario.initial.q);
    if (const Json* v = find(root, "scheme")) run.scheme = scheme(*v);
    if (const Json* v = find(root, "avoidance")) {
      requireObject(*v, "avoidance");
      rejectUnknownKeys(*v, "avoidance.", {"acceleration_limit", "arm_optimal_rate"});
      if (const Json* a = find(*v, "acceleration_limit"))
        run.avoidanceAccelerationLimit = number(*a, "avoidance.acceleration_limit");
      if (const Json* a = find(*v, "arm_optimal_rate"))
        run.armOptimalRate = number(*a, "avoidance.arm_optimal_rate");
    }
    if (const Json* v = find(root, "gains")) {
      requireObject(*v, "gains");
      rejectUnknownKeys(*v, "gains.", {"joints", "platform"});
      if (const Json* g = find(*v, "joints")) run.jointGains = jointGains(*g);
      if (const Json* g = find(*v, "platform")) run.platformGains = vec3(*g, "gains.platform");
    }
    if (const Json* v = find(root, "margins")) {
      requireObject(*v, "margins");
      rejectUnknownKeys(*v, "margins.", {"tom1", "tom2"});
      if (const Json* m = find(*v, "tom1")) run.margins.tom1 = number(*m, "margins.tom1");
      if (const Json* m = find(*v, "tom2")) run.margins.tom2 = number(*m, "margins.tom2");
    }
    if (const Json* v = find(root, "rolling_friction"))
      run.terrain.rollingFriction = number(*v, "rolling_friction");
    return scenario;
  }

 private:
  int jointIndex(const std::string& name, const std::string& key) const {
    for (int i = 0; i < model_.jointCount(); ++i)
      if (model_.joints()[static_cast<std::size_t>(i)].name == name) return i;
    std::string joints;
    for (const ArmJoint& joint : model_.joints())
      joints += (joints.empty() ? "" : ", ") + joint.name;
    fail(ErrorKind::UnknownName, key + "." + name,
         "no arm joint of that name (the arm's joints: " + joints + ")");
  }

  // One value per joint: an array in the model's joint order, or an object keyed by joint
  // name in which a joint left out keeps its value in `values`.
  void perJoint(const Json& value, const std::string& key, Eigen::VectorXd& values) const {
    if (value.is_object()) {
      for (const auto& [name, entry] : value.items())
        values[jointIndex(name, key)] = number(entry, key + "." + name);
    } else {
      values =
          numbers(value, key, static_cast<std::size_t>(model_.jointCount()), "one per arm joint");
    }
  }

  State initialState(const Json& root) const {
    State state = makeState(model_);
    const Json* initial = find(root, "initial");
    if (initial == nullptr) return state;
    requireObject(*initial, "initial");
    rejectUnknownKeys(*initial, "initial.",
                      {"q", "slope_deg", "heading_deg", "payload", "tool_wrench"});
    if (const Json* q = find(*initial, "q")) {
      state.q.setZero();
      perJoint(*q, "initial.q", state.q);
    }
    if (const Json* v = find(*initial, "slope_deg"))
      state.slope = radians(number(*v, "initial.slope_deg"));
    if (const Json* v = find(*initial, "heading_deg"))
      state.heading = radians(number(*v, "initial.heading_deg"));
    if (const Json* payload = find(*initial, "payload")) {
      requireObject(*payload, "initial.payload");
      rejectUnknownKeys(*payload, "initial.payload.", {"mass", "com"});
      if (const Json* v = find(*payload, "mass"))
        state.payload.mass = number(*v, "initial.payload.mass");
      if (const Json* v = find(*payload, "com"))
        state.payload.com = vec3(*v, "initial.payload.com");
    }
    if (const Json* v = find(*initial, "tool_wrench"))
      state.toolWrench = numbers(*v, "initial.tool_wrench", 6);
    return state;
  }

  PlatformProfile platform(const Json& value) const {
    if (!value.is_array())
      fail(ErrorKind::WrongType, "platform", "expected an array of pieces, got " + describe(value));
    PlatformProfile profile;
    for (std::size_t s = 0; s < value.size(); ++s) {
      const std::string key = "platform[" + std::to_string(s) + "]";
      const Json& piece = value[s];
      requireObject(piece, key);
      rejectUnknownKeys(piece, key + ".", {"start", "velocity", "acceleration"});
      VelocitySegment segment;
      if (const Json* v = find(piece, "start")) segment.start = number(*v, key + ".start");
      if (const Json* v = find(piece, "velocity")) segment.velocity = vec3(*v, key + ".velocity");
      if (const Json* v = find(piece, "acceleration"))
        segment.acceleration = vec3(*v, key + ".acceleration");
      profile.segments.push_back(segment);
    }
    return profile;
  }

  ArmTask arm(const Json& value, const Eigen::VectorXd& initialQ) const {
    requireObject(value, "arm");
    const Json* type = find(value, "type");
    if (type == nullptr)
      fail(ErrorKind::MissingKey, "arm.type",
           "missing (one of: hold, joint_trajectory, tool_path)");
    const std::string kind = string(*type, "arm.type");
    ArmTask task;
    if (kind == "hold") {
      rejectUnknownKeys(value, "arm.", {"type"});
    } else if (kind == "joint_trajectory") {
      rejectUnknownKeys(value, "arm.", {"type", "interpolation", "waypoints"});
      task.kind = ArmTaskKind::JointTrajectory;
      if (const Json* v = find(value, "interpolation")) {
        const std::string interpolation = string(*v, "arm.interpolation");
        if (interpolation == "smooth") {
          task.interpolation = JointInterpolation::Smooth;
        } else if (interpolation != "linear") {
          fail(ErrorKind::OutOfRange, "arm.interpolation",
               "'" + interpolation + "' is not one of: linear, smooth");
        }
      }
      const Json* waypoints = find(value, "waypoints");
      if (waypoints == nullptr || !waypoints->is_array())
        fail(ErrorKind::WrongType, "arm.waypoints",
             "expected an array of {\"time\": s, \"q\": ...}");
      Eigen::VectorXd previous = initialQ;
      for (std::size_t w = 0; w < waypoints->size(); ++w) {
        const std::string key = "arm.waypoints[" + std::to_string(w) + "]";
        const Json& entry = (*waypoints)[w];
        requireObject(entry, key);
        rejectUnknownKeys(entry, key + ".", {"time", "q"});
        const Json* time = find(entry, "time");
        const Json* q = find(entry, "q");
        if (time == nullptr) fail(ErrorKind::MissingKey, key + ".time", "missing");
        if (q == nullptr) fail(ErrorKind::MissingKey, key + ".q", "missing");
        JointWaypoint waypoint;
        waypoint.time = number(*time, key + ".time");
        waypoint.q = previous;  // joints left out of an object keep the previous waypoint's q
        perJoint(*q, key + ".q", waypoint.q);
        previous = waypoint.q;
        task.waypoints.push_back(waypoint);
      }
    } else if (kind == "tool_path") {
      rejectUnknownKeys(value, "arm.",
                        {"type", "center", "amplitude", "angular_frequency", "phase",
                         "start_at_tool", "gain", "damping"});
      task.kind = ArmTaskKind::ToolPath;
      ToolPath& path = task.toolPath;
      if (const Json* v = find(value, "center")) path.center = vec3(*v, "arm.center");
      if (const Json* v = find(value, "amplitude")) path.amplitude = vec3(*v, "arm.amplitude");
      if (const Json* v = find(value, "angular_frequency"))
        path.angularFrequency = vec3(*v, "arm.angular_frequency");
      if (const Json* v = find(value, "phase")) path.phase = vec3(*v, "arm.phase");
      if (const Json* v = find(value, "start_at_tool")) {
        if (!v->is_boolean())
          fail(ErrorKind::WrongType, "arm.start_at_tool",
               "expected true or false, got " + describe(*v));
        path.startAtTool = v->get<bool>();
      }
      if (const Json* v = find(value, "gain")) task.inverseKinematics.gain = number(*v, "arm.gain");
      if (const Json* v = find(value, "damping"))
        task.inverseKinematics.damping = number(*v, "arm.damping");
    } else {
      fail(ErrorKind::OutOfRange, "arm.type",
           "'" + kind + "' is not one of: hold, joint_trajectory, tool_path");
    }
    return task;
  }

  AvoidanceScheme scheme(const Json& value) const {
    if (!value.is_number_integer() || value.get<long>() < 1 || value.get<long>() > 3) {
      fail(ErrorKind::OutOfRange, "scheme",
           "expected 1 (arm held), 2 (arm adjustment) or 3 (arm and platform), got " +
               describe(value));
    }
    return static_cast<AvoidanceScheme>(value.get<int>());
  }

  std::vector<double> jointGains(const Json& value) const {
    Eigen::VectorXd gains = Eigen::Map<const Eigen::VectorXd>(
        parameters_.jointGains.data(), static_cast<Eigen::Index>(parameters_.jointGains.size()));
    if (value.is_number()) {
      gains.setConstant(number(value, "gains.joints"));
    } else {
      perJoint(value, "gains.joints", gains);
    }
    return {gains.data(), gains.data() + gains.size()};
  }

  const Model& model_;
  const Parameters& parameters_;
};

}  // namespace

ScenarioRobot parseScenarioRobot(const std::string& text, const std::string& fileName) {
  const Json root = strict_json::parse(text, fileName);
  ScenarioRobot robot;
  if (!root.is_object()) return robot;  // parseScenarioJson names the problem
  const auto it = root.find("robot");
  if (it == root.end()) return robot;
  const Json& value = *it;
  const fs::path folder = fs::path(fileName).parent_path();
  const auto relative = [&](const std::string& path) {
    std::error_code ignored;
    const fs::path candidate = folder / path;
    return fs::path(path).is_relative() && fs::exists(candidate, ignored) ? candidate.string()
                                                                          : path;
  };
  const auto stringAt = [&](const Json& v, const std::string& key) {
    if (!v.is_string() || v.get<std::string>().empty())
      throw InputError(ErrorKind::WrongType, fileName, key,
                       "expected a non-empty string, got " + describe(v));
    return v.get<std::string>();
  };
  if (!value.is_object())
    throw InputError(ErrorKind::WrongType, fileName, "robot",
                     "expected an object, got " + describe(value));
  for (const auto& [key, entry] : value.items()) {
    if (key == "model") {
      robot.model = relative(stringAt(entry, "robot.model"));
    } else if (key == "profile") {
      robot.profile = relative(stringAt(entry, "robot.profile"));
    } else if (key == "package_paths") {
      if (!entry.is_array())
        throw InputError(ErrorKind::WrongType, fileName, "robot.package_paths",
                         "expected an array of strings, got " + describe(entry));
      for (std::size_t i = 0; i < entry.size(); ++i)
        robot.packagePaths.push_back(
            relative(stringAt(entry[i], "robot.package_paths[" + std::to_string(i) + "]")));
    } else {
      throw InputError(ErrorKind::UnknownKey, fileName, "robot." + key,
                       "unknown key (expected one of: model, profile, package_paths)");
    }
  }
  if (robot.model.empty())
    throw InputError(ErrorKind::MissingKey, fileName, "robot.model", "missing");
  return robot;
}

Scenario parseScenarioJson(const Model& model, const Parameters& parameters,
                           const std::string& text, const std::string& fileName) {
  const Json root = strict_json::parse(text, fileName);
  Scenario scenario = ScenarioReader(model, parameters, fileName).read(root);
  try {
    validateScenario(model, scenario);
  } catch (const DescriptionError& error) {
    throw InputError(error.kind(), fileName, "", error.what());
  } catch (const std::invalid_argument& error) {
    throw InputError(ErrorKind::OutOfRange, fileName, "", error.what());
  }
  return scenario;
}

std::string simulationCsv(const Model& model, const SimulationHistory& history) {
  const int n = model.jointCount();
  const int axes = model.axisCount();
  std::vector<CsvColumn> columns{{"t", history.time, {}}};
  appendRowColumns(columns, "q", history.q.topRows(n));
  appendRowColumns(columns, "qd", history.qd.topRows(n));
  const char* const velocity[] = {"v_x", "v_y", "w_z"};
  for (int i = 0; i < 3; ++i) {
    CsvColumn column{velocity[i], {}, {}};
    column.numbers.assign(history.platformVelocity.row(i).begin(),
                          history.platformVelocity.row(i).end());
    columns.push_back(std::move(column));
  }
  appendRowColumns(columns, "tom_", history.tom.topRows(axes));
  appendRowColumns(columns, "dtom_", history.deltaTom.topRows(axes));
  columns.push_back({"sigma", history.sigma, {}});
  columns.push_back({"sqrt_sigma", history.sqrtSigma, {}});
  appendRowColumns(columns, "support_", history.supportForces.topRows(axes));
  appendRowColumns(columns, "tau_", history.jointTorque.topRows(n));
  CsvColumn status{"status", {}, {}};
  for (TipOverStatus s : history.status) status.text.emplace_back(toString(s));
  columns.push_back(std::move(status));
  return csvText(columns);
}

std::string simulationSummaryJson(const Scenario& scenario, const SimulationSummary& summary,
                                  double secondsPerStep) {
  nlohmann::ordered_json json;
  json["scenario"] = scenario.name;
  json["duration"] = summary.duration;
  json["steps"] = summary.steps;
  json["samples"] = summary.steps + 1;
  json["max_abs_delta_tom"] = summary.maxAbsDeltaTom;
  json["tom_max"] = summary.tomMax;
  json["rms_sqrt_sigma"] = summary.rmsSqrtSigma;
  json["mean_sqrt_sigma"] = summary.meanSqrtSigma;
  json["stable"] = summary.stable;
  json["stop_requested"] = summary.stopRequested;
  if (scenario.arm.kind == ArmTaskKind::ToolPath) json["max_tool_error"] = summary.maxToolError;
  if (secondsPerStep >= 0.0) json["seconds_per_step"] = secondsPerStep;
  return json.dump(2) + "\n";
}

std::string table3Json(const std::vector<Table3Comparison>& rows, double fittedArmX) {
  const auto columns = [](double maxAbsDeltaTom, double tomMax, double rmsSqrtSigma, bool stable) {
    nlohmann::ordered_json side;
    side["max_abs_delta_tom"] = maxAbsDeltaTom;
    side["tom_max"] = tomMax;
    side["rms_sqrt_sigma"] = rmsSqrtSigma;
    side["stable"] = stable;
    return side;
  };
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Table3Comparison& row : rows) {
    nlohmann::ordered_json entry;
    entry["case"] = row.paper.caseNumber;
    entry["scheme"] = static_cast<int>(row.paper.scheme);
    entry["ours"] =
        columns(row.ours.maxAbsDeltaTom, row.ours.tomMax, row.ours.rmsSqrtSigma, row.ours.stable);
    entry["ours"]["end_of_run"] = {{"max_abs_delta_tom", row.ours.finalMaxAbsDeltaTom},
                                   {"tom_max", row.ours.finalTomMax},
                                   {"sqrt_sigma", row.ours.finalSqrtSigma}};
    entry["paper"] = columns(row.paper.maxAbsDeltaTom, row.paper.tomMax, row.paper.rmsSqrtSigma,
                             row.paper.stable);
    list.push_back(entry);
  }
  nlohmann::ordered_json result;
  result["rows"] = list;
  result["x_R"] = {{"value", fittedArmX},
                   {"fitted", true},
                   {"note",
                    "O_R's x in frame M, m: not in the paper; fitted so that scheme 1's static "
                    "TOM_max is Table 3's -412.98 N·m (docs/theory.md)"}};
  return result.dump(2) + "\n";
}

}  // namespace tipover
