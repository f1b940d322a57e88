// From the URDF tree and the profile to the model description and its parameters: choose the
// platform, wheels, arm and tool (or detect them, docs/profile-format.md), then collapse
// every link into the rigid body it rides on. The steps are split by what they do:
// robot_builder.cpp (platform, arm, bodies, tool), contacts.cpp (wheels, support polygon,
// frame M) and assembly.cpp (the description, the parameters, the drawing, loadRobot).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loader_internal.hpp"

namespace tipover::detail {

inline constexpr int kPlatformBody = -1;
inline constexpr int kArmRootBody = 0;
// The fewest state joints a chain needs to be an arm whose tip is a tool (a pan-tilt head
// has two).
inline constexpr int kArmJointsMin = 4;

std::string inQuotes(const std::string& name);
std::string formatted(double value);
std::string formatted(const Vec3& v);

// A point where the robot touches the ground, in the platform link's frame.
struct Contact {
  std::string link;  // empty for an explicit polygon vertex
  double radius = 0.0;
  Vec3 point = Vec3::Zero();
  bool onHull = true;  // a corner of the support polygon
  std::string name;    // the profile's contact_names entry; empty: numbered in polygon order
  std::string
      source;  // detected contacts: what touches (wheel, caster, the platform) and its shape
};

// A link that may touch the ground and the joints between it and the platform.
struct GroundPath {
  int link = -1;
  int wheel = -1;   // the continuous joint it rolls on (axis not vertical), or -1
  int swivel = -1;  // the vertical joint above it (a caster's swivel, a steering joint), or -1
  std::vector<int> joints;
};

// What loadRobot returns, but the model as a description still to be checked.
struct BuiltRobot {
  ModelDescription model;
  Parameters parameters;
  RobotDescription drawing;
  std::vector<std::string> detected;
};

class RobotBuilder {
 public:
  RobotBuilder(UrdfRobot robot, std::optional<Profile> profile, std::vector<LoadWarning>& warnings)
      : robot_(std::move(robot)), profile_(std::move(profile)), warnings_(warnings) {}

  // Every step in order. Throws ModelError.
  BuiltRobot build();
  // The error a model description refused by Model's constructor becomes: the polygon's file
  // and element for a polygon problem (kind NoSupportPolygon), the profile (or URDF) otherwise.
  [[nodiscard]] ModelError refused(const DescriptionError& error) const;

 private:
  const std::string& urdfFile() const { return robot_.file; }
  const std::string& profileFile() const { return profile_->file; }
  [[noreturn]] void failInProfile(ErrorKind kind, const std::string& key,
                                  const std::string& problem) const {
    throw ModelError(kind, profileFile(), key, problem);
  }
  void noteDetected(const std::string& sentence) { result_.detected.push_back(sentence); }
  const UrdfLink& link(int index) const { return robot_.links[index]; }
  int linkCount() const { return static_cast<int>(robot_.links.size()); }
  const UrdfJoint& joint(int index) const { return robot_.joints[index]; }
  Pose inPlatform(int linkIndex) const {
    return linkInRoot_[platform_].inverse().compose(linkInRoot_[linkIndex]);
  }
  int armIndexOf(int jointIndex) const;
  int treeIndexOf(int jointIndex) const;  // state joints 0..n−1, then mimics; −1 for neither
  int treeJoint(int k) const;             // the URDF joint of tree joint k
  bool rollsOnPlatform(int jointIndex) const;
  bool movesFreely(int jointIndex) const;  // actuated, not a wheel or on a ground path
  struct MimicSource {
    int leader = -1;  // the URDF joint a mimic finally follows
    double multiplier = 1.0;
    double offset = 0.0;
  };
  MimicSource resolveMimic(int jointIndex) const;

  // robot_builder.cpp
  double heldValue(int jointIndex) const;
  void computeLinkPoses();
  void checkHeldJoints() const;
  void choosePlatform();
  void chooseArm();
  void detectArm();
  void findParents();
  bool armRootCarriesTheBase() const;
  void assignBodies();
  void checkContactsRideOnPlatform();
  void chooseTools();
  int deepestFixedLink(int linkIndex) const;
  bool isFinger(int jointIndex) const;
  bool carriesStateJoint(int linkIndex) const;
  std::vector<int> armEnds() const;
  int longestChainEnd() const;
  std::string profileForHints() const;

  // contacts.cpp
  void chooseContacts();
  void nameContactsFromProfile();
  void collectGroundLinks(int linkIndex, GroundPath path, std::vector<GroundPath>& out);
  void detectContacts();
  std::string groundSource(const GroundPath& path, const char* shape) const;
  void orderContactsCounterclockwise();
  void markHullCorners(const Mat3& mAxes);
  void chooseFrameM();

  // drive.cpp
  void chooseDrive();

  // assembly.cpp
  Pose bodyFrame(int body) const;
  Pose inBody(int body, int linkIndex) const;
  void fillModel();
  void fillParameters();
  std::vector<bool> stateJointMask(const std::string& key,
                                   const std::vector<std::string>& names) const;
  ArmJoint armJoint(int i) const;
  void applyProfileLimits(ModelDescription& model);
  std::vector<double> perJoint(const PerJointValues& values, int n) const;
  void fillDrawing();

  UrdfRobot robot_;
  std::optional<Profile> profile_;
  std::vector<LoadWarning>& warnings_;
  BuiltRobot result_;

  std::vector<Pose> linkInRoot_;
  int platform_ = -1;
  int armRoot_ = -1;
  std::vector<int> tools_;         // link indices, the first tool first
  std::vector<int> arm_;           // the state joints' URDF indices, in state order
  std::vector<int> mimics_;        // the mimic joints that follow a state joint
  std::vector<int> treeParent_;    // per tree joint, the tree joint it hangs from, −1 the root
  std::vector<int> bodyOf_;        // per link
  std::vector<Contact> contacts_;  // polygon order
  std::vector<int> wheelLinks_;    // parallel to contacts_, empty for an explicit polygon
  std::vector<int> groundJoints_;  // joints between the platform and detected contacts
  std::string polygonFile_;
  std::string polygonElement_;
  Pose platformToM_;
};

}  // namespace tipover::detail
