#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "readable_json.hpp"
#include "strict_json.hpp"
#include "tipover/io/csv.hpp"
#include "tipover/io/map_json.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;
using strict_json::describe;

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr long kMaxCells = 10'000'000;

// A parameter as the spec names it: the value in the spec's unit times `toSi` is SI.
struct ParameterInfo {
  const char* name;
  SweepParameter parameter;
  const char* unit;
  const char* label;
  double toSi;
};

constexpr ParameterInfo kParameters[] = {
    {"joint", SweepParameter::JointPosition, "deg", "", kDegree},
    {"tool_x", SweepParameter::ToolX, "m", "tool x in frame R", 1.0},
    {"tool_y", SweepParameter::ToolY, "m", "tool y in frame R", 1.0},
    {"tool_z", SweepParameter::ToolZ, "m", "tool z in frame R", 1.0},
    {"payload_mass", SweepParameter::PayloadMass, "kg", "payload mass", 1.0},
    {"slope", SweepParameter::Slope, "deg", "slope", kDegree},
    {"heading", SweepParameter::Heading, "deg", "heading", kDegree},
    {"speed", SweepParameter::Speed, "m/s", "speed v_x", 1.0},
    {"acceleration", SweepParameter::Acceleration, "m/s^2", "acceleration dv_x/dt", 1.0},
    {"lateral_acceleration", SweepParameter::LateralAcceleration, "m/s^2",
     "lateral acceleration dv_y/dt", 1.0},
    {"yaw_rate", SweepParameter::YawRate, "rad/s", "yaw rate", 1.0},
};

}  // namespace

std::vector<MapParameterInfo> mapParameters() {
  std::vector<MapParameterInfo> parameters;
  for (const ParameterInfo& info : kParameters)
    parameters.push_back({info.name, info.parameter, info.unit, info.label, info.toSi});
  return parameters;
}

namespace {

std::string parameterNames() {
  std::string names;
  for (const ParameterInfo& info : kParameters)
    names += std::string(names.empty() ? "" : ", ") + info.name;
  return names;
}

std::string columnUnit(const std::string& unit) {
  std::string column;
  for (const char c : unit) column += c == '/' ? '_' : c == '^' ? '\0' : c;
  std::erase(column, '\0');
  return column;
}

class MapSpecReader : strict_json::Reader {
 public:
  MapSpecReader(const Model& model, const Parameters& parameters, std::string fileName)
      : Reader(std::move(fileName)), model_(model), parameters_(parameters) {}

  MapSpec read(const strict_json::Json& root, const std::string& robotName) const {
    if (!root.is_object())
      fail(ErrorKind::WrongType, "", "expected a JSON object, got " + describe(root));
    rejectUnknownKeys(root, "", {"robot", "base_state", "axes", "outputs"});
    MapSpec spec;
    spec.sweep.base = baseState(find(root, "base_state"));
    spec.sweep.ik.ikJoints = parameters_.ikJoints;  // the profile's ik_joints
    const strict_json::Json* axes = find(root, "axes");
    if (axes == nullptr) fail(ErrorKind::MissingKey, "axes", "missing: one or two axes");
    if (!axes->is_array() || axes->empty() || axes->size() > 2)
      fail(ErrorKind::WrongType, "axes",
           "expected an array of one or two axes, got " + describe(*axes));
    for (std::size_t a = 0; a < axes->size(); ++a) readAxis((*axes)[a], a, spec);
    if (spec.sweep.axes.size() == 2 && spec.layout.axes[0].column == spec.layout.axes[1].column)
      fail(ErrorKind::Structure, "axes[1].parameter",
           spec.layout.axes[1].column + " is already axes[0]");
    if (const strict_json::Json* outputs = find(root, "outputs")) {
      requireObject(*outputs, "outputs");
      rejectUnknownKeys(*outputs, "outputs.", {"margins"});
      if (const strict_json::Json* margins = find(*outputs, "margins")) {
        if (!margins->is_boolean())
          fail(ErrorKind::WrongType, "outputs.margins",
               "expected true or false, got " + describe(*margins));
        spec.sweep.margins = margins->get<bool>();
      }
    }
    if (cellCount(spec.sweep) > kMaxCells)
      fail(ErrorKind::OutOfRange, "axes",
           std::to_string(cellCount(spec.sweep)) + " cells; at most " + std::to_string(kMaxCells));
    fillLayout(root, robotName, spec);
    return spec;
  }

 private:
  State baseState(const strict_json::Json* value) const {
    if (value == nullptr) return makeState(model_);
    if (value->is_string()) {
      std::string path = value->get<std::string>();
      if (path.empty())
        fail(ErrorKind::WrongType, "base_state",
             "expected a state file or a state object, got \"\"");
      if (fs::path(path).is_relative()) path = (fs::path(fileName_).parent_path() / path).string();
      return readStateFile(model_, path);
    }
    if (!value->is_object())
      fail(ErrorKind::WrongType, "base_state",
           "expected a state file or a state object, got " + describe(*value));
    try {
      return parseStateJson(model_, value->dump(), fileName_);
    } catch (const InputError& error) {
      const std::string problem = std::string(error.what()).substr(fileName_.size() + 2);
      throw InputError(error.kind(), fileName_,
                       "base_state" + (error.key().empty() ? "" : "." + error.key()),
                       error.key().empty() ? problem : problem.substr(error.key().size() + 2));
    }
  }

  const ParameterInfo& parameterInfo(const strict_json::Json& axis, const std::string& key) const {
    const strict_json::Json* parameter = find(axis, "parameter");
    if (parameter == nullptr)
      fail(ErrorKind::MissingKey, key + ".parameter", "missing (one of: " + parameterNames() + ")");
    const std::string name = string(*parameter, key + ".parameter");
    for (const ParameterInfo& info : kParameters)
      if (name == info.name) return info;
    fail(ErrorKind::UnknownName, key + ".parameter",
         "unknown parameter '" + name + "' (expected one of: " + parameterNames() + ")");
  }

  int jointOf(const strict_json::Json& axis, const std::string& key, bool isJoint) const {
    const strict_json::Json* joint = find(axis, "joint");
    if (!isJoint) {
      if (joint != nullptr)
        fail(ErrorKind::Structure, key + ".joint", "only a \"joint\" axis names a joint");
      return -1;
    }
    if (joint == nullptr) fail(ErrorKind::MissingKey, key + ".joint", "missing: which joint");
    const std::string name = string(*joint, key + ".joint");
    for (int i = 0; i < model_.jointCount(); ++i)
      if (model_.joints()[static_cast<std::size_t>(i)].name == name) return i;
    fail(ErrorKind::UnknownName, key + ".joint", "the arm has no joint '" + name + "'");
  }

  // The axis's values in the spec's unit, from from/to and step or count.
  std::vector<double> values(const strict_json::Json& axis, const std::string& key) const {
    const strict_json::Json* from = find(axis, "from");
    const strict_json::Json* to = find(axis, "to");
    if (from == nullptr) fail(ErrorKind::MissingKey, key + ".from", "missing");
    if (to == nullptr) fail(ErrorKind::MissingKey, key + ".to", "missing");
    const double a = number(*from, key + ".from"), b = number(*to, key + ".to");
    if (a == b)
      fail(ErrorKind::OutOfRange, key + ".to",
           "empty range: from and to are both " + describe(*to));
    if (a > b)
      fail(ErrorKind::OutOfRange, key + ".to",
           "reversed range: to " + describe(*to) + " is below from " + describe(*from));
    const strict_json::Json* step = find(axis, "step");
    const strict_json::Json* count = find(axis, "count");
    if ((step == nullptr) == (count == nullptr))
      fail(ErrorKind::WrongType, key, "give either step or count");
    long n = 0;
    double delta = 0.0;
    if (step != nullptr) {
      delta = number(*step, key + ".step");
      if (delta == 0.0) fail(ErrorKind::OutOfRange, key + ".step", "a step of 0");
      if (delta < 0.0)
        fail(ErrorKind::OutOfRange, key + ".step", "must be positive, got " + describe(*step));
      const double steps = std::floor((b - a) / delta * (1.0 + 1e-12));
      if (steps >= kMaxCells)
        fail(ErrorKind::OutOfRange, key + ".step",
             "too small: more than " + std::to_string(kMaxCells) + " values");
      n = static_cast<long>(steps) + 1;
    } else {
      if (!count->is_number_integer() || count->get<long>() < 2)
        fail(ErrorKind::WrongType, key + ".count",
             "expected a whole number of at least 2, got " + describe(*count));
      n = count->get<long>();
      if (n > kMaxCells)
        fail(ErrorKind::OutOfRange, key + ".count", "at most " + std::to_string(kMaxCells));
      delta = (b - a) / static_cast<double>(n - 1);
    }
    if (n < 2) fail(ErrorKind::OutOfRange, key + ".step", "larger than the range: one value only");
    std::vector<double> result(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k)
      result[static_cast<std::size_t>(k)] =
          k == n - 1 && count ? b : a + delta * static_cast<double>(k);
    return result;
  }

  void checkRange(const SweepAxis& axis, const std::string& key,
                  const std::vector<double>& shown) const {
    const double low = axis.values.front(), high = axis.values.back();
    if (axis.parameter == SweepParameter::JointPosition) {
      const ArmJoint& joint = model_.joints()[static_cast<std::size_t>(axis.joint)];
      if (low < joint.lowerLimit)
        fail(ErrorKind::OutOfRange, key + ".from",
             describe(shown.front()) + " is below the joint's lower limit");
      if (high > joint.upperLimit)
        fail(ErrorKind::OutOfRange, key + ".to",
             describe(shown.back()) + " is above the joint's upper limit");
    }
    if (axis.parameter == SweepParameter::PayloadMass && low < 0.0)
      fail(ErrorKind::OutOfRange, key + ".from", "a negative payload mass");
    if (axis.parameter == SweepParameter::Slope && (low < -90.0 * kDegree || high > 90.0 * kDegree))
      fail(ErrorKind::OutOfRange, low < -90.0 * kDegree ? key + ".from" : key + ".to",
           "a slope beyond 90 deg");
  }

  void readAxis(const strict_json::Json& axis, std::size_t a, MapSpec& spec) const {
    const std::string key = "axes[" + std::to_string(a) + "]";
    requireObject(axis, key);
    rejectUnknownKeys(axis, key + ".", {"parameter", "joint", "from", "to", "step", "count"});
    const ParameterInfo& info = parameterInfo(axis, key);
    SweepAxis sweepAxis;
    sweepAxis.parameter = info.parameter;
    sweepAxis.joint = jointOf(axis, key, info.parameter == SweepParameter::JointPosition);
    MapAxisLayout layout;
    layout.parameter = info.name;
    layout.unit = info.unit;
    layout.label = std::string(info.label) + " (" + info.unit + ")";
    double toSi = info.toSi;
    if (sweepAxis.joint >= 0) {
      const ArmJoint& joint = model_.joints()[static_cast<std::size_t>(sweepAxis.joint)];
      layout.joint = joint.name;
      if (joint.type == JointType::Prismatic) {
        layout.unit = "m";
        toSi = 1.0;
      }
      layout.label = joint.name + " (" + layout.unit + ")";
    }
    layout.column =
        (layout.joint.empty() ? layout.parameter : layout.joint) + "_" + columnUnit(layout.unit);
    layout.values = values(axis, key);
    for (const double value : layout.values) sweepAxis.values.push_back(value * toSi);
    checkRange(sweepAxis, key, layout.values);
    layout.base = baseValue(sweepAxis, spec.sweep.base) / toSi;
    spec.sweep.axes.push_back(std::move(sweepAxis));
    spec.layout.axes.push_back(std::move(layout));
  }

  double baseValue(const SweepAxis& axis, const State& base) const {
    PositionIkWorkspace ik(model_);
    return sweepValue(model_, axis, base, ik);
  }

  void fillLayout(const strict_json::Json& root, const std::string& robotName,
                  MapSpec& spec) const {
    MapLayout& layout = spec.layout;
    layout.robot = robotName;
    for (int i = 0; i < model_.axisCount(); ++i) layout.axisNames.push_back(model_.axisName(i));
    for (const ArmJoint& joint : model_.joints()) {
      layout.jointNames.push_back(joint.name);
      layout.jointRevolute.push_back(joint.type == JointType::Revolute);
    }
    layout.tom1 = parameters_.margins.tom1;
    layout.tom2 = parameters_.margins.tom2;
    layout.ik = hasToolAxis(spec.sweep);
    layout.margins = spec.sweep.margins;
    // The fingerprint: the spec as written (keys sorted), the base state it resolved to and
    // the model's mass properties (and the IK's joints when the profile names them), so parts
    // of another spec or another robot are refused.
    strict_json::Json identity = root;
    identity.erase("robot");
    const State& base = spec.sweep.base;
    std::string text = identity.dump();
    text += '|';
    text += robotName;
    std::vector<double> numbers(base.q.begin(), base.q.end());
    numbers.insert(numbers.end(), base.qd.begin(), base.qd.end());
    numbers.insert(numbers.end(), base.qdd.begin(), base.qdd.end());
    numbers.insert(numbers.end(), base.toolWrench.begin(), base.toolWrench.end());
    for (int k = 0; k < 3; ++k)
      numbers.insert(numbers.end(), {base.platform.velocity[k], base.platform.acceleration[k],
                                     base.payload.com[k]});
    numbers.insert(numbers.end(),
                   {base.slope, base.heading, base.payload.mass, model_.platform().mass,
                    model_.armRoot().mass, layout.tom1, layout.tom2});
    for (const RigidBodyInertia& body : model_.armBodies()) numbers.push_back(body.mass);
    for (const bool moves : parameters_.ikJoints) numbers.push_back(moves ? 1.0 : 0.0);
    for (const double x : numbers) {
      text += ',';
      text += shortestNumber(x);
    }
    layout.fingerprint = fingerprintOf(text);
  }

  const Model& model_;
  const Parameters& parameters_;
};

}  // namespace

MapSpec parseMapSpec(const Model& model, const Parameters& parameters, const std::string& robotName,
                     const std::string& text, const std::string& fileName) {
  return MapSpecReader(model, parameters, fileName)
      .read(strict_json::parse(text, fileName), robotName);
}

}  // namespace tipover
