#include <algorithm>
#include <numbers>
#include <string>

#include "strict_json.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {
namespace {

using strict_json::describe;
using strict_json::Json;

// Reads one state object, naming the file and the key in every complaint about its shape;
// validateState judges the values (limits, signs) afterwards.
class StateReader : strict_json::Reader {
 public:
  StateReader(const Model& model, std::string fileName)
      : Reader(std::move(fileName)), model_(model) {}

  State read(const Json& root) const {
    if (!root.is_object())
      fail(ErrorKind::WrongType, "", "expected a JSON object, got " + describe(root));
    rejectUnknownKeys(
        root, "",
        {"q", "qd", "qdd", "platform", "slope_deg", "heading_deg", "payload", "tool_wrench"});
    // At rest on flat ground with the default payload; q is zero when left out, not clamped.
    State state = makeState(model_);
    const auto joints = static_cast<std::size_t>(model_.jointCount());
    state.q = jointVector(root, "q", joints);
    state.qd = jointVector(root, "qd", joints);
    state.qdd = jointVector(root, "qdd", joints);
    if (const Json* platform = find(root, "platform")) {
      requireObject(*platform, "platform");
      rejectUnknownKeys(*platform, "platform.", {"velocity", "acceleration"});
      state.platform.velocity = optionalVec3(*platform, "platform.", "velocity", Vec3::Zero());
      state.platform.acceleration =
          optionalVec3(*platform, "platform.", "acceleration", Vec3::Zero());
    }
    state.slope = radians(optionalNumber(root, "slope_deg"));
    state.heading = radians(optionalNumber(root, "heading_deg"));
    if (const Json* payload = find(root, "payload")) {
      requireObject(*payload, "payload");
      rejectUnknownKeys(*payload, "payload.", {"mass", "com"});
      if (const Json* mass = find(*payload, "mass"))
        state.payload.mass = number(*mass, "payload.mass");
      state.payload.com = optionalVec3(*payload, "payload.", "com", state.payload.com);
    }
    if (const Json* wrench = find(root, "tool_wrench")) {
      state.toolWrench = numbers(*wrench, "tool_wrench", 6);
    }
    return state;
  }

 private:
  double optionalNumber(const Json& object, const char* key) const {
    const Json* value = find(object, key);
    return value == nullptr ? 0.0 : number(*value, key);
  }

  // A list in state order, or an object keyed by state joint name (those left out are 0).
  Eigen::VectorXd jointVector(const Json& object, const char* key, std::size_t joints) const {
    const Json* value = find(object, key);
    if (value == nullptr || !value->is_object()) {
      if (value == nullptr) return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints));
      return numbers(*value, key, joints, "one per arm joint");
    }
    Eigen::VectorXd result = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints));
    for (const auto& item : value->items()) {
      // Named, not a structured binding: clang 14 (scripts/fuzz) cannot capture one.
      const std::string& name = item.key();
      const Json& entry = item.value();
      const std::string entryKey = std::string(key) + "." + name;
      const auto& all = model_.joints();
      const auto found = std::find_if(all.begin(), all.end(),
                                      [&](const ArmJoint& joint) { return joint.name == name; });
      if (found == all.end()) fail(ErrorKind::UnknownName, entryKey, "no state joint of that name");
      result[found - all.begin()] = number(entry, entryKey);
    }
    return result;
  }

  Vec3 optionalVec3(const Json& object, const std::string& prefix, const char* key,
                    const Vec3& absent) const {
    const Json* value = find(object, key);
    return value == nullptr ? absent : vec3(*value, prefix + key);
  }

  const Model& model_;
};

}  // namespace

State parseStateJson(const Model& model, const std::string& text, const std::string& fileName) {
  const Json root = strict_json::parse(text, fileName);
  State state = StateReader(model, fileName).read(root);
  try {
    validateState(model, state);
  } catch (const std::invalid_argument& error) {
    throw InputError(ErrorKind::OutOfRange, fileName, "", error.what());
  }
  return state;
}

State readStateFile(const Model& model, const std::string& path) {
  return parseStateJson(model, readInputFile(path), path == "-" ? "<stdin>" : path);
}

}  // namespace tipover
