// Loading a robot: a URDF (through urdfdom) and its robot profile (JSON) become a Model for
// the core and a RobotDescription for drawing. urdfdom types stay inside the .cpp.
#pragma once

#include "tipover/core/model.hpp"

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tipover {

// A file that cannot be used. what() is one line: "<file>: <element>: <problem>".
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string file, std::string element, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }

 private:
  std::string file_;
  std::string element_;
};

// The robot touches no ground: no wheels were found (or fewer than three) and no profile gives
// a support polygon. A base plate (LoadOptions::basePlate) would stand it up.
class NoGroundContactError : public ModelError {
 public:
  using ModelError::ModelError;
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
  Pose origin;                       // in the link frame
  Vec3 size = Vec3::Zero();          // box edge lengths, m
  double radius = 0.0;               // cylinder, sphere, m
  double length = 0.0;               // cylinder, along its z, m
  std::string meshUri;               // as written in the URDF
  std::string meshPath;              // resolved file, empty when not found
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
  std::string profilePath;                // empty: <urdf stem>.profile.json beside the URDF if present
  std::vector<std::string> packagePaths;  // roots searched for package://PKG/... (PKG/ under a root)
  // Stand the robot on a base plate (as the profile key "base_plate" does); the profile then
  // gives no wheels or support_polygon.
  std::optional<BasePlateRequest> basePlate;
};

struct LoadedRobot {
  Model model;
  RobotDescription description;
  std::vector<LoadWarning> warnings;
  std::vector<std::string> detected;      // what was found without a profile, one sentence each
  std::string urdfPath;
  std::string profilePath;                // empty when none was used
};

// Throws ModelError for a file that cannot be used.
[[nodiscard]] LoadedRobot loadRobot(const LoadOptions& options);

// "paper-wmm" and the other folders of models/: the URDF path of a built-in model, looked up
// in TIPOVER_MODELS_DIR (environment), the source tree and the install tree. Empty when
// `name` is no built-in model.
[[nodiscard]] std::string builtinModelUrdf(const std::string& name);

}  // namespace tipover
