// Loading a robot: a URDF (through urdfdom) and its robot profile (JSON) become a Model and
// its Parameters for the core and a RobotDescription for drawing. urdfdom types stay inside
// the .cpp.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tipover/core/errors.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"

namespace tipover {

// A file that cannot be used. what() is one line: "<file>: <element>: <problem>". kind()
// says what is wrong (errors.hpp): Unreadable (a missing file, a folder), Syntax (malformed
// XML or JSON), UnknownKey, MissingKey, WrongType (a profile value of the wrong type or
// length), OutOfRange (a number not finite, negative, unordered), UnknownName (a link or joint
// the URDF does not have), NoSupportPolygon (no wheels reach the ground, too few contacts, a
// polygon that is not convex: a base plate would help), UnsupportedJoint (an arm joint that
// is fixed, floating or planar, an unknown joint type), Structure (an arm that is not one
// chain, a tool off the arm, a wheel or the platform moved by the arm, no arm at all).
class ModelError : public std::runtime_error {
 public:
  ModelError(ErrorKind kind, std::string file, std::string element, const std::string& problem);
  [[nodiscard]] ErrorKind kind() const { return kind_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& element() const { return element_; }

 private:
  ErrorKind kind_;
  std::string file_;
  std::string element_;
};

// Something that loads but deserves the user's attention (inertia breaking the triangle
// inequality, a missing mesh, a detected default).
struct LoadWarning {
  std::string file;
  std::string element;
  std::string message;
};

struct VisualGeometry {
  enum class Kind { Mesh, Box, Cylinder, Sphere };
  Kind kind = Kind::Box;
  Pose origin;               // in the link frame
  Vec3 size = Vec3::Zero();  // box edge lengths, m
  double radius = 0.0;       // cylinder, sphere, m
  double length = 0.0;       // cylinder, along its z, m
  std::string meshUri;       // as written in the URDF
  std::string meshPath;      // resolved file, empty when not found
  Vec3 meshScale = Vec3::Ones();
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);
};

// Where a link is drawn: it rides on the platform (body -1, pose in frame M) or on arm body
// b (0 = arm root link, i = moved by arm joint i; pose in that body's frame).
struct LinkDescription {
  std::string name;
  int body = -1;
  Pose poseInBody;
  std::vector<VisualGeometry> visuals;
};

struct RobotDescription {
  std::vector<LinkDescription> links;
};

// A fixed-base arm stood on a rectangular plate under its platform (root) link: each side
// given in metres, or left out to be sized from the geometry (base_plate.hpp).
struct BasePlateRequest {
  std::optional<double> width;  // along the platform link's x
  std::optional<double> depth;  // along its y
};

struct LoadOptions {
  std::string urdfPath;
  std::string profilePath;  // empty: <urdf stem>.profile.json beside the URDF if present
  std::vector<std::string>
      packagePaths;  // roots searched for package://PKG/... (PKG/ under a root)
  // Stand the robot on a base plate (as the profile key "base_plate" does); the profile then
  // gives no wheels or support_polygon.
  std::optional<BasePlateRequest> basePlate;
};

struct LoadedRobot {
  // A robot with `model`, its default parameters and nothing else (loadRobot fills the rest).
  explicit LoadedRobot(Model robotModel)
      : model(std::move(robotModel)), parameters(defaultParameters(model)) {}

  Model model;
  Parameters parameters;  // the profile's margins, gains, limits and terrain; defaults otherwise
  RobotDescription description;
  std::vector<LoadWarning> warnings;
  std::vector<std::string> detected;  // what was found without a profile, one sentence each
  std::string urdfPath;
  std::string profilePath;  // empty when none was used
};

// Throws ModelError for a file that cannot be used.
[[nodiscard]] LoadedRobot loadRobot(const LoadOptions& options);

// "paper-wmm" and the other folders of models/: the URDF path of a built-in model, looked up
// in TIPOVER_MODELS_DIR (environment), the source tree and the install tree. Empty when
// `name` is no built-in model.
[[nodiscard]] std::string builtinModelUrdf(const std::string& name);

}  // namespace tipover
