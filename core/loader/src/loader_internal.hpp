// What the loader's translation units share: the URDF as plain data (no urdfdom types), the
// parsed profile, and the functions that produce them.
#pragma once

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tipover/loader/base_plate.hpp"
#include "tipover/loader/loader.hpp"

class TiXmlElement;

namespace tipover::detail {

enum class UrdfJointKind { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };

// <mimic joint multiplier offset>: q = multiplier · q_joint + offset.
struct UrdfMimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
};

struct UrdfJoint {
  std::string name;
  UrdfJointKind kind = UrdfJointKind::Fixed;
  int parent = -1;  // link indices
  int child = -1;
  Pose origin;  // child link frame at q = 0 in the parent link frame
  Vec3 axis = Vec3::UnitX();
  bool hasLimits = false;
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
  std::optional<UrdfMimic> mimic;
};

struct UrdfLink {
  std::string name;
  bool hasInertial = false;
  RigidBodyInertia inertia;  // in the link frame
  std::vector<VisualGeometry> visuals;
  std::vector<VisualGeometry> collisions;  // <collision> shapes (rgba unused)
  std::optional<double> roundRadius;       // of the first cylinder or sphere (visual or collision)
  int parentJoint = -1;
  std::vector<int> childJoints;  // in document order
};

// The robot tree, links and joints in document order.
struct UrdfRobot {
  std::string file;
  std::string name;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  std::map<std::string, int> linkIndex;
  std::map<std::string, int> jointIndex;
  int root = -1;
};

// Reads and checks a URDF; mesh URIs are resolved with `options.packagePaths`. Throws
// ModelError; appends warnings (missing meshes, suspicious inertias, unsupported joints).
UrdfRobot readUrdf(const LoadOptions& options, std::vector<LoadWarning>& warnings);

// Refuses a URDF text with a NUL byte, past the size or depth limit or declaring entities
// (before an XML parser sees it), and a tree with an unnamed or twice-named link or joint, a
// link with two parent joints or two roots. Throws ModelError.
void checkUrdfText(const std::string& text, const std::string& file);
void checkUrdfTree(const TiXmlElement& robot, const std::string& file);
// Refuses a number of `element` not finite or outside [low, high]: "<what> 1e+30 is above...".
void checkWithin(const std::string& file, const std::string& element, const std::string& what,
                 std::initializer_list<double> values, double low, double high);

// Why a package:// URI leaves its package's folder ("..", an absolute rest); empty if not.
std::string packageUriProblem(const std::string& uri);

// The file a mesh URI names (relative to the URDF's folder, package://, file://), or empty.
std::string resolveMeshPath(const std::string& uri, const std::string& urdfPath,
                            const std::vector<std::string>& packagePaths);

// A number or a list of numbers in the profile.
struct PerJointValues {
  std::string key;
  std::vector<double> values;  // one value: applies to every joint
  bool single = false;
};

struct WheelsEntry {
  std::vector<std::string> links;
  std::optional<double> radius;
};

// The profile as written; absent keys stay empty.
struct Profile {
  std::string file;
  std::optional<std::string> platformLink;
  std::optional<std::vector<std::string>> armJoints;
  std::optional<std::map<std::string, double>> heldJoints;  // rad or m, joints off the state
  std::optional<std::string> toolLink;
  std::optional<std::vector<std::string>> tools;  // "tools": several tool links
  std::optional<WheelsEntry> wheels;
  std::optional<std::vector<Vec3>> supportPolygon;
  std::optional<DriveType> drive;
  std::optional<std::vector<std::string>> contactNames;  // in the order wheels/support_polygon list
  std::optional<Pose> frameM;
  std::optional<Payload> payload;
  std::optional<TipOverMargins> margins;
  std::optional<PerJointValues> jointGains;
  std::optional<std::vector<std::string>> avoidanceJoints;  // the joints Eq. 36 may move
  std::optional<std::vector<std::string>> ikJoints;         // the joints the IK may move
  std::optional<Vec3> platformGains;
  std::optional<std::vector<std::pair<double, double>>> jointLimits;
  std::optional<PerJointValues> jointRateLimits;
  std::optional<std::pair<Vec3, Vec3>> platformVelocityLimits;  // min, max
  std::optional<Vec3> platformAccelerationLimits;  // |ξ̇| per component, m/s², m/s², rad/s²
  std::optional<Vec3> platformJerkLimits;          // |ξ⃛| per component, m/s³, m/s³, rad/s³
  std::optional<double> jointAccelerationLimit;    // the avoidance's |q̈|, rad/s² (or m/s²)
  std::optional<TerrainParameters> terrain;
  std::optional<BasePlateRequest> basePlate;  // "base_plate"
};

// Reads a profile; link and joint names are checked against `robot`. Throws ModelError.
Profile readProfile(const std::string& path, const UrdfRobot& robot);

// Builds the model, its parameters and the description of `robot` with `profile`. Throws
// ModelError.
LoadedRobot buildRobot(UrdfRobot robot, std::optional<Profile> profile,
                       std::vector<LoadWarning> warnings, const std::string& urdfPath,
                       std::string profilePath);

// Replaces the profile's ground contacts by the plate asked for (sized from a stand-in build
// of `robot`); returns the sentence for `detected`. Throws ModelError.
std::string standOnPlate(const UrdfRobot& robot, std::optional<Profile>& profile,
                         const BasePlateRequest& request);

// The file name without its folder, for messages that name a second file.
std::string fileName(const std::string& path);

}  // namespace tipover::detail
