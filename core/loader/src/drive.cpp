// The drive type: given by the profile, or read from the wheels' joints (docs/profile-format.md).
#include <algorithm>
#include <cctype>
#include <cmath>

#include "robot_builder.hpp"

namespace tipover::detail {
namespace {

bool mentions(const std::string& name, const char* word) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find(word) != std::string::npos;
}

}  // namespace

// Driven wheels are on continuous joints whose axis is not vertical and that no swivel
// carries; a vertical revolute joint above a wheel steers it (Ackermann). Driven axes not all
// parallel, rollers on a wheel (continuous joints below it) or a wheel named mecanum or omni:
// omnidirectional. Otherwise two driven wheels are a differential drive, more a skid-steer.
void RobotBuilder::chooseDrive() {
  DriveType& drive = result_.model.drive;
  if (profile_ && profile_->drive) {
    drive = *profile_->drive;
    return;
  }
  std::vector<int> driven;
  bool steered = false, omni = false;
  for (int l : wheelLinks_) {
    int wheel = -1, swivel = -1;
    for (int k = l; k != platform_ && link(k).parentJoint >= 0;
         k = joint(link(k).parentJoint).parent) {
      const int j = link(k).parentJoint;
      if (joint(j).kind == UrdfJointKind::Fixed) continue;
      const bool vertical =
          std::abs((inPlatform(k).rotation * joint(j).axis.normalized()).z()) > 0.9;
      if (vertical) swivel = j;
      if (!vertical && joint(j).kind == UrdfJointKind::Continuous)
        wheel = j;  // the outermost: a roller's wheel
    }
    if (wheel < 0 || std::find(driven.begin(), driven.end(), wheel) != driven.end()) continue;
    if (swivel >= 0 && joint(swivel).kind == UrdfJointKind::Continuous) continue;  // a caster
    steered = steered || swivel >= 0;
    driven.push_back(wheel);
    const UrdfLink& rim = link(joint(wheel).child);
    omni = omni || mentions(rim.name, "mecanum") || mentions(rim.name, "omni") ||
           std::any_of(rim.childJoints.begin(), rim.childJoints.end(),
                       [&](int j) { return joint(j).kind == UrdfJointKind::Continuous; });
  }
  if (driven.empty()) return;
  const Vec3 first =
      inPlatform(joint(driven[0]).child).rotation * joint(driven[0]).axis.normalized();
  for (int j : driven) {
    const Vec3 axis = inPlatform(joint(j).child).rotation * joint(j).axis.normalized();
    omni = omni || std::abs(axis.dot(first)) < 0.999;
  }
  drive = steered              ? DriveType::Ackermann
          : omni               ? DriveType::Omnidirectional
          : driven.size() <= 2 ? DriveType::Differential
                               : DriveType::SkidSteer;
  std::string sentence = std::string("drive: ") + toString(drive) + ", from " +
                         std::to_string(driven.size()) + " driven wheel(s):";
  for (std::size_t i = 0; i < driven.size(); ++i)
    sentence += (i == 0 ? " " : ", ") + inQuotes(joint(driven[i]).name);
  noteDetected(sentence);
}

}  // namespace tipover::detail
