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

int RobotBuilder::treeIndexOf(int jointIndex) const {
  if (const int i = armIndexOf(jointIndex); i >= 0) return i;
  const auto found = std::find(mimics_.begin(), mimics_.end(), jointIndex);
  return found == mimics_.end() ? -1 : static_cast<int>(arm_.size() + (found - mimics_.begin()));
}

int RobotBuilder::treeJoint(int k) const {
  const auto n = static_cast<int>(arm_.size());
  return k < n ? arm_[static_cast<std::size_t>(k)] : mimics_[static_cast<std::size_t>(k - n)];
}

// A continuous joint on the platform carrying a cylinder or sphere rolls: a wheel, even when a
// profile's support_polygon leaves the contacts undetected.
bool RobotBuilder::rollsOnPlatform(int j) const {
  if (joint(j).kind != UrdfJointKind::Continuous || !link(joint(j).child).roundRadius) return false;
  for (int l = joint(j).parent; link(l).parentJoint >= 0; l = joint(link(l).parentJoint).parent) {
    if (isActuated(joint(link(l).parentJoint).kind)) return false;
  }
  return true;
}

bool RobotBuilder::movesFreely(int j) const {
  return isActuated(joint(j).kind) && !rollsOnPlatform(j) &&
         std::find(wheelLinks_.begin(), wheelLinks_.end(), joint(j).child) == wheelLinks_.end() &&
         std::find(groundJoints_.begin(), groundJoints_.end(), j) == groundJoints_.end();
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
  for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j) {
    if (joint(j).mimic) resolveMimic(j);  // refuses an unknown leader and a cycle
  }
  if (profile_ && profile_->armJoints) {
    const std::vector<std::string>& names = *profile_->armJoints;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const int index = robot_.jointIndex.at(names[i]);
      const std::string key = "arm_joints[" + std::to_string(i) + "]";
      if (!isActuated(joint(index).kind)) {
        failInProfile(ErrorKind::UnsupportedJoint, key,
                      "joint " + inQuotes(names[i]) + " is not revolute, continuous or prismatic");
      }
      if (joint(index).mimic) {
        failInProfile(ErrorKind::Structure, key,
                      "joint " + inQuotes(names[i]) + " is a mimic of " +
                          inQuotes(joint(resolveMimic(index).leader).name) + ", which moves it");
      }
      arm_.push_back(index);
    }
  } else {
    detectArm();
  }
  for (int j = 0; j < static_cast<int>(robot_.joints.size()); ++j) {
    if (joint(j).mimic && movesFreely(j) && armIndexOf(resolveMimic(j).leader) >= 0)
      mimics_.push_back(j);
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

// The joint a mimic joint finally follows, through mimics of mimics, with the composed
// multiplier and offset. Throws naming the joint for an unknown leader or a cycle.
RobotBuilder::MimicSource RobotBuilder::resolveMimic(int j) const {
  MimicSource source{j, 1.0, 0.0};
  std::vector<int> seen{j};
  while (const auto& mimic = joint(source.leader).mimic) {
    const std::string element = "joint " + inQuotes(joint(source.leader).name);
    const auto leader = robot_.jointIndex.find(mimic->joint);
    if (leader == robot_.jointIndex.end()) {
      throw ModelError(ErrorKind::Structure, urdfFile(), element,
                       "<mimic> follows " + inQuotes(mimic->joint) + ", which is no joint");
    }
    if (std::find(seen.begin(), seen.end(), leader->second) != seen.end()) {
      throw ModelError(ErrorKind::Structure, urdfFile(), "joint " + inQuotes(joint(j).name),
                       "<mimic> joints form a cycle through " + inQuotes(mimic->joint));
    }
    // q = m_a (m_b q_leader + o_b) + o_a.
    source.offset += source.multiplier * mimic->offset;
    source.multiplier *= mimic->multiplier;
    source.leader = leader->second;
    seen.push_back(leader->second);
  }
  return source;
}

// Every freely moving joint that mimics none, depth-first from the root in document order.
void RobotBuilder::detectArm() {
  std::function<void(int)> visit = [&](int linkIndex) {
    for (int j : link(linkIndex).childJoints) {
      if (movesFreely(j) && !joint(j).mimic) arm_.push_back(j);
      visit(joint(j).child);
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
                         " state joints, every revolute/prismatic joint but the wheels and "
                         "mimics, depth-first:";
  for (std::size_t i = 0; i < arm_.size(); ++i)
    sentence += (i == 0 ? " " : ", ") + inQuotes(joint(arm_[i]).name);
  noteDetected(sentence);
}

// The tree joint each tree joint hangs from (−1: the arm root, i.e. a body fixed to the
// platform), and the arm root: the parent link of the topmost tree joint above the first
// state joint.
void RobotBuilder::findParents() {
  const int tree = static_cast<int>(arm_.size() + mimics_.size());
  treeParent_.assign(static_cast<std::size_t>(tree), -1);
  for (int k = 0; k < tree; ++k) {
    for (int l = joint(treeJoint(k)).parent; link(l).parentJoint >= 0;) {
      const int j = link(l).parentJoint;
      if (treeIndexOf(j) >= 0) {
        treeParent_[static_cast<std::size_t>(k)] = treeIndexOf(j);
        break;
      }
      l = joint(j).parent;
    }
  }
  int top = 0;
  while (treeParent_[static_cast<std::size_t>(top)] >= 0) top = treeParent_[top];
  armRoot_ = joint(treeJoint(top)).parent;
  for (int k = static_cast<int>(arm_.size()); k < tree; ++k) {
    const std::string& name = joint(treeJoint(k)).name;
    noteDetected("mimic: " + inQuotes(name) + " follows " +
                 inQuotes(joint(resolveMimic(treeJoint(k)).leader).name));
  }
}

// Which rigid body each link rides on: the platform, the arm root or arm body i (1-based).
void RobotBuilder::assignBodies() {
  findParents();
  for (int l = platform_; link(l).parentJoint >= 0; l = joint(link(l).parentJoint).parent) {
    if (const int i = treeIndexOf(link(l).parentJoint); i >= 0) {
      throw ModelError(ErrorKind::Structure, profile_ ? profileFile() : urdfFile(), "platform_link",
                       "link " + inQuotes(link(platform_).name) + " moves with arm joint " +
                           inQuotes(joint(treeJoint(i)).name));
    }
  }
  bodyOf_.assign(robot_.links.size(), kPlatformBody);
  std::function<void(int, int)> visit = [&](int linkIndex, int inherited) {
    int body = inherited;
    if (linkIndex == platform_) {
      body = kPlatformBody;
    } else if (linkIndex == armRoot_) {
      body = kArmRootBody;
    } else if (const int j = link(linkIndex).parentJoint; j >= 0 && treeIndexOf(j) >= 0) {
      body = treeIndexOf(j) + 1;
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
                           " moves with arm joint " + inQuotes(joint(treeJoint(body - 1)).name));
    }
  }
}

void RobotBuilder::chooseTool() {
  if (profile_ && profile_->toolLink) {
    tool_ = robot_.linkIndex.at(*profile_->toolLink);
    if (bodyOf_[tool_] <= kArmRootBody) {
      failInProfile(ErrorKind::Structure, "tool_link",
                    "link " + inQuotes(*profile_->toolLink) + " moves with no arm joint");
    }
    return;
  }
  // ROS-Industrial's all-zero tool frame, often prefixed ("ur5_arm_tool0").
  for (int l = 0; l < linkCount(); ++l) {
    const std::string& name = link(l).name;
    if (bodyOf_[l] > kArmRootBody && name.size() >= 5 && name.ends_with("tool0")) {
      tool_ = l;
      noteDetected("tool: " + inQuotes(name) + ", riding on arm joint " +
                   inQuotes(joint(treeJoint(bodyOf_[l] - 1)).name));
      return;
    }
  }
  // The deepest link reached through fixed joints from where the longest chain ends.
  const int chainEnd = longestChainEnd();
  tool_ = chainEnd;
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
  visit(chainEnd, 0);
  noteDetected("tool: " + inQuotes(link(tool_).name) + ", the deepest link fixed to " +
               inQuotes(link(chainEnd).name) + ", where the longest chain of arm joints ends");
}

// The link that ends the chain with the most state joints from the arm root (the first met,
// depth-first, on a tie). Fingers do not count: the joints of a link (a palm) from which two
// or more tree joints hang that carry no state joint below them (mimic tips may).
int RobotBuilder::longestChainEnd() const {
  std::function<bool(int)> carriesStateJoint = [&](int linkIndex) {
    for (int j : link(linkIndex).childJoints) {
      if (armIndexOf(j) >= 0 || carriesStateJoint(joint(j).child)) return true;
    }
    return false;
  };
  const auto isFinger = [&](int j) {
    const auto& siblings = link(joint(j).parent).childJoints;
    const auto moving =
        std::count_if(siblings.begin(), siblings.end(), [&](int s) { return treeIndexOf(s) >= 0; });
    return moving >= 2 && !carriesStateJoint(joint(j).child);
  };
  int best = -1, bestDepth = 0;
  std::function<void(int, int, int)> visit = [&](int linkIndex, int depth, int end) {
    if (depth > bestDepth) {
      bestDepth = depth;
      best = end;
    }
    for (int j : link(linkIndex).childJoints) {
      const bool counts = armIndexOf(j) >= 0 && !isFinger(j);
      visit(joint(j).child, depth + (counts ? 1 : 0), counts ? joint(j).child : end);
    }
  };
  visit(armRoot_, 0, armRoot_);
  return best < 0 ? joint(arm_.back()).child : best;
}

// The profile a message advises to edit: the one in use, else the one beside the URDF.
std::string RobotBuilder::profileForHints() const {
  if (profile_) return fileName(profileFile());
  return std::filesystem::path(urdfFile()).stem().string() + ".profile.json";
}

}  // namespace tipover::detail
