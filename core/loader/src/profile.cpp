// The robot profile (docs/profile-format.md): JSON read strictly, every problem reported with
// the key it concerns.
#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "loader_internal.hpp"
#include "tipover/core/input_limits.hpp"

namespace tipover::detail {
namespace {

using Json = nlohmann::json;

// Follows a SAX parse to name the key where the JSON text stops making sense.
class KeyPathLocator : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return beginValue(); }
  bool boolean(bool) override { return beginValue(); }
  bool number_integer(number_integer_t) override { return beginValue(); }
  bool number_unsigned(number_unsigned_t) override { return beginValue(); }
  bool number_float(number_float_t, const string_t&) override { return beginValue(); }
  bool string(string_t&) override { return beginValue(); }
  bool binary(binary_t&) override { return beginValue(); }
  bool start_object(std::size_t) override { return beginContainer(false); }
  bool key(string_t& key) override {
    levels_.back().key = key;
    return true;
  }
  bool end_object() override { return endContainer(); }
  bool start_array(std::size_t) override { return beginContainer(true); }
  bool end_array() override { return endContainer(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    failedPath_ = path();
    return false;
  }

  const std::string& failedPath() const { return failedPath_; }

 private:
  struct Level {
    bool array = false;
    int index = -1;
    std::string key;
  };

  bool beginValue() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }
  bool beginContainer(bool array) {
    beginValue();
    levels_.push_back({array, -1, {}});
    return true;
  }
  bool endContainer() {
    levels_.pop_back();
    return true;
  }
  // The innermost array is at the element that failed, one past the last complete one.
  std::string path() const {
    std::string text;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const Level& level = levels_[i];
      if (level.array) {
        const int index = i + 1 == levels_.size() ? level.index + 1 : level.index;
        text += '[';
        text += std::to_string(index);
        text += ']';
      } else if (!level.key.empty()) {
        text += (text.empty() ? "" : ".") + level.key;
      }
    }
    return text;
  }

  std::vector<Level> levels_;
  std::string failedPath_;
};

// nlohmann's messages start with "[json.exception.parse_error.101] ".
std::string withoutExceptionTag(const std::string& message) {
  const auto end = message.find("] ");
  return message.front() == '[' && end != std::string::npos ? message.substr(end + 2) : message;
}

Json parseJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ModelError(ErrorKind::Unreadable, path, "",
                     std::string("cannot open the profile: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (const auto nul = limits::nulByte(text.str()))
    throw ModelError(ErrorKind::Syntax, path, "byte " + std::to_string(*nul),
                     "a NUL byte: not a text file");
  try {
    return Json::parse(text.str());
  } catch (const Json::exception& e) {
    KeyPathLocator locator;
    Json::sax_parse(text.str(), &locator);
    throw ModelError(ErrorKind::Syntax, path,
                     locator.failedPath().empty() ? "JSON" : locator.failedPath(),
                     withoutExceptionTag(e.what()));
  }
}

std::string indexed(const std::string& key, std::size_t index) {
  return key + "[" + std::to_string(index) + "]";
}

// Reads values out of the JSON, naming the profile file and the key of anything wrong.
class ProfileReader {
 public:
  ProfileReader(std::string file, const UrdfRobot& robot) : file_(std::move(file)), robot_(robot) {}

  [[noreturn]] void fail(ErrorKind kind, const std::string& key, const std::string& problem) const {
    throw ModelError(kind, file_, key, problem);
  }

  void requireKeys(const Json& object, const std::string& key,
                   std::initializer_list<const char*> allowed) const {
    requireType(object, key, Json::value_t::object, "an object");
    for (const auto& item : object.items()) {
      bool known = false;
      std::string list;
      for (const char* name : allowed) {
        known = known || item.key() == name;
        list += (list.empty() ? "" : ", ") + std::string(name);
      }
      if (!known) {
        fail(ErrorKind::UnknownKey, key.empty() ? item.key() : key + "." + item.key(),
             "unknown key (allowed: " + list + ")");
      }
    }
  }

  double number(const Json& value, const std::string& key) const {
    if (!value.is_number())
      fail(ErrorKind::WrongType, key, std::string("expected a number, found ") + value.type_name());
    const double number = value.get<double>();
    if (const std::string problem =
            limits::rangeProblem(number, -limits::kMagnitude, limits::kMagnitude);
        !problem.empty())
      fail(ErrorKind::OutOfRange, key, problem);
    return number;
  }

  double nonNegative(const Json& value, const std::string& key) const {
    const double number = this->number(value, key);
    if (number < 0.0)
      fail(ErrorKind::OutOfRange, key, "must not be negative (" + std::to_string(number) + ")");
    return number;
  }

  std::vector<double> numbers(const Json& value, const std::string& key, std::size_t size) const {
    requireType(value, key, Json::value_t::array, "an array");
    if (size != 0 && value.size() != size) {
      fail(ErrorKind::WrongType, key,
           "expected " + std::to_string(size) + " numbers, found " + std::to_string(value.size()));
    }
    std::vector<double> numbers;
    for (std::size_t i = 0; i < value.size(); ++i)
      numbers.push_back(number(value[i], indexed(key, i)));
    return numbers;
  }

  Vec3 vec3(const Json& value, const std::string& key) const {
    const std::vector<double> v = numbers(value, key, 3);
    return Vec3(v[0], v[1], v[2]);
  }

  std::string text(const Json& value, const std::string& key) const {
    if (!value.is_string())
      fail(ErrorKind::WrongType, key, std::string("expected a string, found ") + value.type_name());
    return value.get<std::string>();
  }

  std::string linkName(const Json& value, const std::string& key) const {
    std::string name = text(value, key);
    if (robot_.linkIndex.count(name) == 0)
      fail(ErrorKind::UnknownName, key, "no link named '" + name + "' in " + fileName(robot_.file));
    return name;
  }

  std::string jointName(const Json& value, const std::string& key) const {
    std::string name = text(value, key);
    if (robot_.jointIndex.count(name) == 0)
      fail(ErrorKind::UnknownName, key,
           "no joint named '" + name + "' in " + fileName(robot_.file));
    return name;
  }

  // A non-empty list of joint names, none twice (arm_joints, avoidance_joints, ik_joints).
  std::vector<std::string> jointNames(const Json& value, const std::string& key) const {
    requireArray(value, key);
    if (value.empty()) fail(ErrorKind::WrongType, key, "lists no joint");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < value.size(); ++i) {
      std::string name = jointName(value[i], indexed(key, i));
      if (std::find(names.begin(), names.end(), name) != names.end())
        fail(ErrorKind::UnknownKey, indexed(key, i), "'" + name + "' is listed twice");
      names.push_back(std::move(name));
    }
    return names;
  }

  void requireArray(const Json& value, const std::string& key) const {
    requireType(value, key, Json::value_t::array, "an array");
  }

  void requireObject(const Json& value, const std::string& key) const {
    requireType(value, key, Json::value_t::object, "an object");
  }

  Pose pose(const Json& value, const std::string& key) const {
    requireKeys(value, key, {"xyz", "rpy"});
    Pose pose;
    if (value.contains("xyz")) pose.translation = vec3(value["xyz"], key + ".xyz");
    if (value.contains("rpy")) {
      const Vec3 rpy = vec3(value["rpy"], key + ".rpy");
      // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
      pose.rotation =
          (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
              .toRotationMatrix();
    }
    return pose;
  }

  double positive(const Json& value, const std::string& key) const {
    const double number = this->number(value, key);
    if (!(number > 0.0))
      fail(ErrorKind::OutOfRange, key, "must be positive (" + std::to_string(number) + ")");
    return number;
  }

  // A positive number for every joint, or a list of them.
  PerJointValues perJoint(const Json& value, const std::string& key) const {
    PerJointValues result;
    result.key = key;
    if (value.is_number()) {
      result.single = true;
      result.values = {positive(value, key)};
      return result;
    }
    if (!value.is_array())
      fail(ErrorKind::WrongType, key,
           std::string("expected a number or an array of numbers, found ") + value.type_name());
    for (std::size_t i = 0; i < value.size(); ++i)
      result.values.push_back(positive(value[i], indexed(key, i)));
    return result;
  }

 private:
  void requireType(const Json& value, const std::string& key, Json::value_t type,
                   const char* name) const {
    if (value.type() != type)
      fail(ErrorKind::WrongType, key.empty() ? "JSON" : key,
           std::string("expected ") + name + ", found " + value.type_name());
  }

  std::string file_;
  const UrdfRobot& robot_;
};

// "base_plate": true (sized from the geometry) or {"width": m, "depth": m}, either side left
// out to be sized; not beside wheels or support_polygon.
BasePlateRequest readBasePlate(const ProfileReader& read, const Json& root) {
  if (root.contains("wheels") || root.contains("support_polygon"))
    read.fail(ErrorKind::Structure, "base_plate",
              "give either base_plate or wheels/support_polygon, not both");
  const Json& plate = root["base_plate"];
  BasePlateRequest request;
  if (plate.is_boolean()) {
    if (!plate.get<bool>())
      read.fail(ErrorKind::WrongType, "base_plate", "false asks for nothing: leave the key out");
    return request;
  }
  read.requireKeys(plate, "base_plate", {"width", "depth"});
  if (plate.contains("width")) request.width = read.positive(plate["width"], "base_plate.width");
  if (plate.contains("depth")) request.depth = read.positive(plate["depth"], "base_plate.depth");
  return request;
}

}  // namespace

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

namespace {

// Which links and joints play which part.
void readRoles(const Json& root, const ProfileReader& read, Profile& profile) {
  if (root.contains("platform_link"))
    profile.platformLink = read.linkName(root["platform_link"], "platform_link");
  if (root.contains("arm_joints"))
    profile.armJoints = read.jointNames(root["arm_joints"], "arm_joints");
  if (root.contains("held_joints")) {
    const Json& held = root["held_joints"];
    read.requireObject(held, "held_joints");
    profile.heldJoints.emplace();
    for (const auto& [name, value] : held.items()) {
      const std::string key = "held_joints." + name;
      (void)read.jointName(Json(name), key);
      (*profile.heldJoints)[name] = read.number(value, key);
    }
  }
  if (root.contains("tool_link")) profile.toolLink = read.linkName(root["tool_link"], "tool_link");
  if (root.contains("tools")) {
    if (profile.toolLink)
      read.fail(ErrorKind::WrongType, "tools", "give either tool_link or tools");
    const Json& tools = root["tools"];
    read.requireArray(tools, "tools");
    if (tools.empty()) read.fail(ErrorKind::WrongType, "tools", "lists no link");
    profile.tools.emplace();
    for (std::size_t i = 0; i < tools.size(); ++i) {
      std::string name = read.linkName(tools[i], indexed("tools", i));
      if (std::find(profile.tools->begin(), profile.tools->end(), name) != profile.tools->end())
        read.fail(ErrorKind::UnknownKey, indexed("tools", i), "'" + name + "' is listed twice");
      profile.tools->push_back(name);
    }
  }
  if (root.contains("drive")) {
    const std::string drive = read.text(root["drive"], "drive");
    for (DriveType type : {DriveType::Differential, DriveType::SkidSteer,
                           DriveType::Omnidirectional, DriveType::Ackermann}) {
      if (drive == toString(type)) profile.drive = type;
    }
    if (!profile.drive) {
      read.fail(ErrorKind::OutOfRange, "drive",
                "'" + drive +
                    "' is no drive type (differential, skid_steer, omnidirectional, ackermann)");
    }
  }
}

void readContactNames(const Json& names, const ProfileReader& read, Profile& profile) {
  read.requireArray(names, "contact_names");
  const std::size_t contacts = profile.wheels           ? profile.wheels->links.size()
                               : profile.supportPolygon ? profile.supportPolygon->size()
                               : profile.basePlate      ? 4
                                                        : 0;
  if (contacts == 0) {
    read.fail(ErrorKind::Structure, "contact_names",
              "names the contacts of wheels or support_polygon, and there are none");
  }
  if (names.size() != contacts) {
    read.fail(ErrorKind::WrongType, "contact_names",
              "has " + std::to_string(names.size()) + " names for " + std::to_string(contacts) +
                  " contacts");
  }
  profile.contactNames.emplace();
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string name = read.text(names[i], indexed("contact_names", i));
    if (name.empty()) read.fail(ErrorKind::WrongType, indexed("contact_names", i), "is empty");
    profile.contactNames->push_back(std::move(name));
  }
}

// Where the robot touches the ground, and frame M.
void readContacts(const Json& root, const ProfileReader& read, Profile& profile) {
  if (root.contains("wheels") && root.contains("support_polygon")) {
    read.fail(ErrorKind::Structure, "wheels", "give either wheels or support_polygon, not both");
  }
  if (root.contains("wheels")) {
    const Json& wheels = root["wheels"];
    read.requireKeys(wheels, "wheels", {"links", "radius"});
    if (!wheels.contains("links")) read.fail(ErrorKind::MissingKey, "wheels.links", "is missing");
    read.requireArray(wheels["links"], "wheels.links");
    profile.wheels.emplace();
    for (std::size_t i = 0; i < wheels["links"].size(); ++i) {
      profile.wheels->links.push_back(
          read.linkName(wheels["links"][i], indexed("wheels.links", i)));
    }
    if (wheels.contains("radius"))
      profile.wheels->radius = read.nonNegative(wheels["radius"], "wheels.radius");
  }
  if (root.contains("support_polygon")) {
    const Json& points = root["support_polygon"];
    read.requireArray(points, "support_polygon");
    if (points.size() < 3)
      read.fail(ErrorKind::NoSupportPolygon, "support_polygon",
                "needs at least 3 points, found " + std::to_string(points.size()));
    profile.supportPolygon.emplace();
    for (std::size_t i = 0; i < points.size(); ++i) {
      profile.supportPolygon->push_back(read.vec3(points[i], indexed("support_polygon", i)));
    }
  }
  if (root.contains("base_plate")) profile.basePlate = readBasePlate(read, root);
  if (root.contains("contact_names")) readContactNames(root["contact_names"], read, profile);
  if (root.contains("frame_M")) profile.frameM = read.pose(root["frame_M"], "frame_M");
}

// What the tool carries, Algorithm 1's margins and the avoidance's gains.
void readPayloadMarginsGains(const Json& root, const ProfileReader& read, Profile& profile) {
  if (root.contains("payload")) {
    const Json& payload = root["payload"];
    read.requireKeys(payload, "payload", {"mass", "com"});
    profile.payload.emplace();
    if (payload.contains("mass"))
      profile.payload->mass = read.nonNegative(payload["mass"], "payload.mass");
    if (payload.contains("com")) profile.payload->com = read.vec3(payload["com"], "payload.com");
  }
  if (root.contains("margins")) {
    const Json& margins = root["margins"];
    read.requireKeys(margins, "margins", {"tom1", "tom2"});
    profile.margins.emplace();
    if (margins.contains("tom1"))
      profile.margins->tom1 = read.number(margins["tom1"], "margins.tom1");
    if (margins.contains("tom2"))
      profile.margins->tom2 = read.number(margins["tom2"], "margins.tom2");
    if (!(profile.margins->tom2 < profile.margins->tom1)) {
      read.fail(ErrorKind::OutOfRange, "margins.tom2",
                limits::shown(profile.margins->tom2) + " must be below margins.tom1 (" +
                    limits::shown(profile.margins->tom1) + ")");
    }
  }
  if (root.contains("joint_gains"))
    profile.jointGains = read.perJoint(root["joint_gains"], "joint_gains");
  if (root.contains("avoidance_joints"))
    profile.avoidanceJoints = read.jointNames(root["avoidance_joints"], "avoidance_joints");
  if (root.contains("ik_joints"))
    profile.ikJoints = read.jointNames(root["ik_joints"], "ik_joints");
  if (root.contains("platform_gains")) {
    profile.platformGains = read.vec3(root["platform_gains"], "platform_gains");
    if (profile.platformGains->minCoeff() < 0.0)
      read.fail(ErrorKind::OutOfRange, "platform_gains", "gains must not be negative");
  }
}

// A triple of positive limits under `key`.
Vec3 positiveTriple(const Json& value, const ProfileReader& read, const std::string& key) {
  (void)read.numbers(value, key, 3);  // an array of three numbers
  Vec3 result;
  for (std::size_t i = 0; i < 3; ++i)
    result[static_cast<int>(i)] = read.positive(value[i], indexed(key, i));
  return result;
}

// The platform's acceleration and jerk limits and the avoidance's joint acceleration limit.
void readAccelerationLimits(const Json& root, const ProfileReader& read, Profile& profile) {
  if (root.contains("platform_acceleration_limits")) {
    profile.platformAccelerationLimits =
        positiveTriple(root["platform_acceleration_limits"], read, "platform_acceleration_limits");
  }
  if (root.contains("platform_jerk_limits")) {
    profile.platformJerkLimits =
        positiveTriple(root["platform_jerk_limits"], read, "platform_jerk_limits");
  }
  if (root.contains("joint_acceleration_limit")) {
    profile.jointAccelerationLimit =
        read.positive(root["joint_acceleration_limit"], "joint_acceleration_limit");
  }
}

// Joint and platform limits, and the terrain.
void readLimitsTerrain(const Json& root, const ProfileReader& read, Profile& profile) {
  if (root.contains("joint_limits")) {
    const Json& limits = root["joint_limits"];
    read.requireArray(limits, "joint_limits");
    profile.jointLimits.emplace();
    for (std::size_t i = 0; i < limits.size(); ++i) {
      const std::vector<double> range = read.numbers(limits[i], indexed("joint_limits", i), 2);
      if (!(range[0] <= range[1]))
        read.fail(ErrorKind::OutOfRange, indexed("joint_limits", i),
                  "lower limit is above the upper limit");
      profile.jointLimits->emplace_back(range[0], range[1]);
    }
  }
  if (root.contains("joint_rate_limits")) {
    profile.jointRateLimits = read.perJoint(root["joint_rate_limits"], "joint_rate_limits");
  }
  if (root.contains("platform_velocity_limits")) {
    const Json& limits = root["platform_velocity_limits"];
    read.requireKeys(limits, "platform_velocity_limits", {"min", "max"});
    const Parameters defaults;
    Vec3 lower = defaults.platformVelocityMin;
    Vec3 upper = defaults.platformVelocityMax;
    if (limits.contains("min")) lower = read.vec3(limits["min"], "platform_velocity_limits.min");
    if (limits.contains("max")) upper = read.vec3(limits["max"], "platform_velocity_limits.max");
    for (int i = 0; i < 3; ++i) {
      if (lower(i) > upper(i))
        read.fail(ErrorKind::OutOfRange, indexed("platform_velocity_limits.min", i),
                  "is above max");
    }
    profile.platformVelocityLimits = std::make_pair(lower, upper);
  }
  readAccelerationLimits(root, read, profile);
  if (root.contains("terrain")) {
    const Json& terrain = root["terrain"];
    read.requireKeys(terrain, "terrain", {"rolling_friction", "traction_coefficient"});
    profile.terrain.emplace();
    if (terrain.contains("rolling_friction")) {
      profile.terrain->rollingFriction =
          read.nonNegative(terrain["rolling_friction"], "terrain.rolling_friction");
    }
    if (terrain.contains("traction_coefficient")) {
      profile.terrain->tractionCoefficient =
          read.positive(terrain["traction_coefficient"], "terrain.traction_coefficient");
    }
  }
}

}  // namespace

Profile readProfile(const std::string& path, const UrdfRobot& robot) {
  const Json root = parseJson(path);
  const ProfileReader read(path, robot);
  read.requireKeys(root, "",
                   {"platform_link",
                    "arm_joints",
                    "held_joints",
                    "tool_link",
                    "tools",
                    "drive",
                    "wheels",
                    "support_polygon",
                    "contact_names",
                    "frame_M",
                    "payload",
                    "margins",
                    "joint_gains",
                    "avoidance_joints",
                    "ik_joints",
                    "platform_gains",
                    "joint_limits",
                    "joint_rate_limits",
                    "platform_velocity_limits",
                    "platform_acceleration_limits",
                    "platform_jerk_limits",
                    "joint_acceleration_limit",
                    "terrain",
                    "base_plate"});
  Profile profile;
  profile.file = path;
  readRoles(root, read, profile);
  readContacts(root, read, profile);
  readPayloadMarginsGains(root, read, profile);
  readLimitsTerrain(root, read, profile);
  return profile;
}

}  // namespace tipover::detail
