// Which links play which part: the platform, the arm and its bodies, the tool (given by the
// profile or detected, docs/profile-format.md).
#include "robot_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>

namespace tipover::detail {

std::string inQuotes(const std::string& name) { return "'" + name + "'"; }

std::string formatted(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string formatted(const Vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", v.x(), v.y(), v.z());
  return text;
}

namespace {

bool isActuated(UrdfJointKind kind) {
  return kind == UrdfJointKind::Revolute || kind == UrdfJointKind::Continuous ||
         kind == UrdfJointKind::Prismatic;
}

}  // namespace

int RobotBuilder::armIndexOf(int jointIndex) const {
  const auto found = std::find(arm_.begin(), arm_.end(), jointIndex);
  return found == arm_.end() ? -1 : static_cast<int>(found - arm_.begin());
}

// Every link frame at q = 0 in the root link's frame.
void RobotBuilder::computeLinkPoses() {
  linkInRoot_.assign(robot_.links.size(), Pose{});
  std::function<void(int)> visit = [&](int linkIndex) {
    for (int j : link(linkIndex).childJoints) {
      linkInRoot_[joint(j).child] = linkInRoot_[linkIndex].compose(joint(j).origin);
      visit(joint(j).child);
    }
  };
  visit(robot_.root);
}

void RobotBuilder::choosePlatform() {
  if (profile_ && profile_->platformLink) {
    platform_ = robot_.linkIndex.at(*profile_->platformLink);
    return;
  }
  platform_ = robot_.root;
  std::string sentence = "platform: " + inQuotes(link(platform_).name) + ", the URDF's root link";
  if (!link(platform_).hasInertial)
    sentence += " (it has no <inertial>; its mass comes from the links fixed to it)";
  noteDetected(sentence);
}

void RobotBuilder::chooseArm() {
  if (profile_ && profile_->armJoints) {
    const std::vector<std::string>& names = *profile_->armJoints;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const int index = robot_.jointIndex.at(names[i]);
      if (!isActuated(joint(index).kind)) {
        failInProfile(ErrorKind::UnsupportedJoint, "arm_joints[" + std::to_string(i) + "]",
                      "joint " + inQuotes(names[i]) + " is not revolute, continuous or prismatic");
      }
      arm_.push_back(index);
    }
    checkArmIsOneChain();
  } else {
    detectArm();
  }
  for (const UrdfJoint& j : robot_.joints) {
    if ((j.kind == UrdfJointKind::Floating || j.kind == UrdfJointKind::Planar) &&
        armIndexOf(robot_.jointIndex.at(j.name)) < 0) {
      warnings_.push_back({urdfFile(), "joint " + inQuotes(j.name),
                           std::string(j.kind == UrdfJointKind::Floating ? "floating" : "planar") +
                               " joint held at its zero pose (treated as fixed)"});
    }
  }
}

// Each arm joint hangs below the previous one, through joints outside the arm only.
void RobotBuilder::checkArmIsOneChain() {
  for (std::size_t i = 1; i < arm_.size(); ++i) {
    const int previousChild = joint(arm_[i - 1]).child;
    for (int l = joint(arm_[i]).parent; l != previousChild;) {
      const int j = link(l).parentJoint;
      if (j < 0 || armIndexOf(j) >= 0) {
        failInProfile(ErrorKind::Structure, "arm_joints[" + std::to_string(i) + "]",
                      "joint " + inQuotes(joint(arm_[i]).name) +
                          " does not hang below the previous arm joint " +
                          inQuotes(joint(arm_[i - 1]).name) + " in " + fileName(urdfFile()));
      }
      l = joint(j).parent;
    }
  }
}

// the chain met first (depth-first, children in document order).
void RobotBuilder::detectArm() {
  std::vector<int> path;
  const auto moves = [&](int j) {
    return isActuated(joint(j).kind) &&
           std::find(wheelLinks_.begin(), wheelLinks_.end(), joint(j).child) == wheelLinks_.end() &&
           std::find(groundJoints_.begin(), groundJoints_.end(), j) == groundJoints_.end();
  };
  std::function<void(int)> visit = [&](int linkIndex) {
    // A link carrying two or more moving joints is a gripper's palm (its fingers) or a
    // branch: the arm ends there.
    const auto& children = link(linkIndex).childJoints;
    const bool branches = std::count_if(children.begin(), children.end(), moves) > 1;
    for (int j : children) {
      const bool counts = moves(j) && !(branches && !path.empty());
      if (counts) path.push_back(j);
      if (path.size() > arm_.size()) arm_ = path;
      visit(joint(j).child);
      if (counts) path.pop_back();
    }
  };
  visit(robot_.root);
  if (arm_.empty()) {
    throw ModelError(
        ErrorKind::Structure, urdfFile(), "arm_joints",
        "no revolute, continuous or prismatic joint outside the wheels; name the arm joints in " +
            profileForHints());
  }
  std::string sentence = "arm: " + std::to_string(arm_.size()) +
                         " joints, the longest chain of revolute/prismatic joints:";
  for (std::size_t i = 0; i < arm_.size(); ++i)
    sentence += (i == 0 ? " " : ", ") + inQuotes(joint(arm_[i]).name);
  noteDetected(sentence);
}

// Which rigid body each link rides on: the platform, the arm root or arm body i (1-based).
void RobotBuilder::assignBodies() {
  armRoot_ = joint(arm_.front()).parent;
  for (int l = platform_; link(l).parentJoint >= 0; l = joint(link(l).parentJoint).parent) {
    if (const int i = armIndexOf(link(l).parentJoint); i >= 0) {
      throw ModelError(ErrorKind::Structure, profile_ ? profileFile() : urdfFile(), "platform_link",
                       "link " + inQuotes(link(platform_).name) + " moves with arm joint " +
                           inQuotes(joint(arm_[i]).name));
    }
  }
  bodyOf_.assign(robot_.links.size(), kPlatformBody);
  std::function<void(int, int)> visit = [&](int linkIndex, int inherited) {
    int body = inherited;
    if (linkIndex == platform_) {
      body = kPlatformBody;
    } else if (linkIndex == armRoot_) {
      body = kArmRootBody;
    } else if (const int j = link(linkIndex).parentJoint; j >= 0 && armIndexOf(j) >= 0) {
      body = armIndexOf(j) + 1;
    }
    bodyOf_[linkIndex] = body;
    for (int j : link(linkIndex).childJoints) visit(joint(j).child, body);
  };
  visit(robot_.root, kPlatformBody);
}

void RobotBuilder::checkContactsRideOnPlatform() {
  for (std::size_t i = 0; i < wheelLinks_.size(); ++i) {
    const int body = bodyOf_[wheelLinks_[i]];
    if (body > kArmRootBody) {
      throw ModelError(ErrorKind::Structure, polygonFile_, polygonElement_,
                       "wheel link " + inQuotes(link(wheelLinks_[i]).name) +
                           " moves with arm joint " + inQuotes(joint(arm_[body - 1]).name));
    }
  }
}

void RobotBuilder::chooseTool() {
  const int lastBody = static_cast<int>(arm_.size());
  const std::string& lastJoint = joint(arm_.back()).name;
  if (profile_ && profile_->toolLink) {
    tool_ = robot_.linkIndex.at(*profile_->toolLink);
    if (bodyOf_[tool_] != lastBody) {
      failInProfile(ErrorKind::Structure, "tool_link",
                    "link " + inQuotes(*profile_->toolLink) +
                        " does not ride on the last arm joint " + inQuotes(lastJoint));
    }
    return;
  }
  // ROS-Industrial's all-zero tool frame, often prefixed ("ur5_arm_tool0").
  for (int l = 0; l < linkCount(); ++l) {
    const std::string& name = link(l).name;
    if (bodyOf_[l] == lastBody && name.size() >= 5 && name.ends_with("tool0")) {
      tool_ = l;
      noteDetected("tool: " + inQuotes(name) + ", riding on the last arm joint " +
                   inQuotes(lastJoint));
      return;
    }
  }
  // The deepest link reached from the last joint's link through fixed joints.
  const int lastLink = joint(arm_.back()).child;
  tool_ = lastLink;
  int deepest = 0;
  std::function<void(int, int)> visit = [&](int linkIndex, int depth) {
    if (depth > deepest) {
      deepest = depth;
      tool_ = linkIndex;
    }
    for (int j : link(linkIndex).childJoints) {
      if (joint(j).kind == UrdfJointKind::Fixed) visit(joint(j).child, depth + 1);
    }
  };
  visit(lastLink, 0);
  noteDetected("tool: " + inQuotes(link(tool_).name) +
               ", the deepest link fixed to the last arm joint's link " +
               inQuotes(link(lastLink).name));
}

// The profile a message advises to edit: the one in use, else the one beside the URDF.
std::string RobotBuilder::profileForHints() const {
  if (profile_) return fileName(profileFile());
  return std::filesystem::path(urdfFile()).stem().string() + ".profile.json";
}

}  // namespace tipover::detail
