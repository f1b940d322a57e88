// Which links play which part: the platform, the arm and its bodies, the tool (given by the
// profile or detected, docs/profile-format.md).
#include "robot_builder.hpp"

#include <Eigen/Geometry>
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

// The value a joint off the state is held at: the profile's held_joints (rad or m), through
// a mimic's leader too; else zero.
double RobotBuilder::heldValue(int j) const {
  if (!profile_ || !profile_->heldJoints) return 0.0;
  const auto& held = *profile_->heldJoints;
  if (const auto found = held.find(joint(j).name); found != held.end()) return found->second;
  if (!joint(j).mimic) return 0.0;
  const MimicSource source = resolveMimic(j);
  const auto leader = held.find(joint(source.leader).name);
  return leader == held.end() ? 0.0 : source.multiplier * leader->second + source.offset;
}

// Every link frame in the root link's frame, joints at zero or at their held value.
void RobotBuilder::computeLinkPoses() {
  linkInRoot_.assign(robot_.links.size(), Pose{});
  std::function<void(int)> visit = [&](int linkIndex) {
    for (int j : link(linkIndex).childJoints) {
      Pose motion;
      if (const double value = heldValue(j); value != 0.0 && isActuated(joint(j).kind)) {
        const Vec3 axis = joint(j).axis.normalized();
        if (joint(j).kind == UrdfJointKind::Prismatic)
          motion.translation = value * axis;
        else
          motion.rotation = Eigen::AngleAxisd(value, axis).toRotationMatrix();
      }
      linkInRoot_[joint(j).child] = linkInRoot_[linkIndex].compose(joint(j).origin).compose(motion);
      visit(joint(j).child);
    }
  };
  visit(robot_.root);
}

// A held joint moves (revolute, continuous, prismatic), is no state joint and no mimic, and
// its value lies within its URDF limits.
void RobotBuilder::checkHeldJoints() const {
  if (!profile_ || !profile_->heldJoints) return;
  for (const auto& [name, value] : *profile_->heldJoints) {
    const int j = robot_.jointIndex.at(name);
    const std::string key = "held_joints." + name;
    if (!isActuated(joint(j).kind))
      failInProfile(ErrorKind::UnsupportedJoint, key, "a fixed joint has nothing to hold");
    if (armIndexOf(j) >= 0)
      failInProfile(ErrorKind::Structure, key, "is a state joint: its value is in the state");
    if (joint(j).mimic)
      failInProfile(ErrorKind::Structure, key, "is a mimic joint: it follows its leader");
    const UrdfJoint& held = joint(j);
    if (held.kind != UrdfJointKind::Continuous && held.hasLimits &&
        (value < held.lower || value > held.upper)) {
      failInProfile(ErrorKind::OutOfRange, key,
                    formatted(value) + " lies outside the joint's limits [" +
                        formatted(held.lower) + ", " + formatted(held.upper) + "]");
    }
  }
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
  checkHeldJoints();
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

// Whether the arm root link is part of the chassis rather than the arm's own base (the
// paper's m0): it is when a wheel, a caster or a ground contact rides on it (no tree joint
// between), as on a base whose massless base_footprint carries the chassis link that the torso
// hangs from. The platform is then one rigid body with it (issue 8 item 5).
bool RobotBuilder::armRootCarriesTheBase() const {
  const auto isBasePart = [&](int linkIndex) {
    const int j = link(linkIndex).parentJoint;
    return std::find(wheelLinks_.begin(), wheelLinks_.end(), linkIndex) != wheelLinks_.end() ||
           (j >= 0 && (rollsOnPlatform(j) || std::find(groundJoints_.begin(), groundJoints_.end(),
                                                       j) != groundJoints_.end()));
  };
  std::function<bool(int)> carries = [&](int linkIndex) {
    if (isBasePart(linkIndex)) return true;
    for (int j : link(linkIndex).childJoints) {
      if (treeIndexOf(j) < 0 && carries(joint(j).child)) return true;
    }
    return false;
  };
  return carries(armRoot_);
}

// Which rigid body each link rides on: the platform, the arm root or arm body i (1-based).
// Every link fixed to the platform rides on it, and so does an arm root that carries the base.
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
  const bool armRootIsOwnBody = !armRootCarriesTheBase();
  std::function<void(int, int)> visit = [&](int linkIndex, int inherited) {
    int body = inherited;
    if (linkIndex == platform_) {
      body = kPlatformBody;
    } else if (linkIndex == armRoot_ && armRootIsOwnBody) {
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

// The profile's tools (tools, or tool_link), else every ROS-Industrial tool frame ("tool0",
// often prefixed: "ur5_arm_tool0") on a tree body, else the tip of every arm, else the tip of
// the longest chain (docs/profile-format.md, "Tools").
void RobotBuilder::chooseTools() {
  if (profile_ && (profile_->tools || profile_->toolLink)) {
    const std::vector<std::string> names =
        profile_->tools ? *profile_->tools : std::vector<std::string>{*profile_->toolLink};
    for (std::size_t i = 0; i < names.size(); ++i) {
      const int tool = robot_.linkIndex.at(names[i]);
      if (bodyOf_[tool] <= kArmRootBody) {
        failInProfile(ErrorKind::Structure,
                      profile_->tools ? "tools[" + std::to_string(i) + "]" : "tool_link",
                      "link " + inQuotes(names[i]) + " moves with no arm joint");
      }
      tools_.push_back(tool);
    }
    return;
  }
  for (int l = 0; l < linkCount(); ++l) {
    const std::string& name = link(l).name;
    if (bodyOf_[l] > kArmRootBody && name.size() >= 5 && name.ends_with("tool0")) {
      tools_.push_back(l);
      noteDetected("tool: " + inQuotes(name) + ", riding on arm joint " +
                   inQuotes(joint(treeJoint(bodyOf_[l] - 1)).name));
    }
  }
  if (!tools_.empty()) return;
  std::vector<int> ends = armEnds();
  const bool arms = !ends.empty();
  if (!arms) ends.push_back(longestChainEnd());
  for (const int chainEnd : ends) {
    tools_.push_back(deepestFixedLink(chainEnd));
    noteDetected("tool: " + inQuotes(link(tools_.back()).name) + ", the deepest link fixed to " +
                 inQuotes(link(chainEnd).name) +
                 (arms ? ", where an arm ends" : ", where the longest chain of arm joints ends"));
  }
}

// The deepest link reached through fixed joints from `linkIndex` (itself if none).
int RobotBuilder::deepestFixedLink(int linkIndex) const {
  int deepest = 0, found = linkIndex;
  std::function<void(int, int)> visit = [&](int l, int depth) {
    if (depth > deepest) {
      deepest = depth;
      found = l;
    }
    for (int j : link(l).childJoints) {
      if (joint(j).kind == UrdfJointKind::Fixed) visit(joint(j).child, depth + 1);
    }
  };
  visit(linkIndex, 0);
  return found;
}

// A finger: a tree joint of a link (a palm) from which two or more tree joints hang that carry
// no state joint below them (mimic tips may).
bool RobotBuilder::isFinger(int j) const {
  const auto& siblings = link(joint(j).parent).childJoints;
  const auto moving =
      std::count_if(siblings.begin(), siblings.end(), [&](int s) { return treeIndexOf(s) >= 0; });
  return moving >= 2 && !carriesStateJoint(joint(j).child);
}

bool RobotBuilder::carriesStateJoint(int linkIndex) const {
  for (int j : link(linkIndex).childJoints) {
    if (armIndexOf(j) >= 0 || carriesStateJoint(joint(j).child)) return true;
  }
  return false;
}

// The links where an arm ends, depth-first: an arm is a chain of at least kArmJointsMin state
// joints (fingers not counted) from the arm root or from the last link where chains branch
// (a torso carrying two arms and a pan-tilt head has two arms).
std::vector<int> RobotBuilder::armEnds() const {
  const auto counts = [&](int j) { return armIndexOf(j) >= 0 && !isFinger(j); };
  std::function<bool(int)> carriesCounted = [&](int l) {
    for (int j : link(l).childJoints)
      if (counts(j) || carriesCounted(joint(j).child)) return true;
    return false;
  };
  std::vector<int> ends;
  std::function<void(int, int, int)> visit = [&](int l, int own, int end) {
    std::vector<int> below;
    for (int j : link(l).childJoints)
      if (counts(j) || carriesCounted(joint(j).child)) below.push_back(j);
    if (below.empty() && own >= kArmJointsMin) ends.push_back(end);
    for (int j : below) {
      const int base = below.size() >= 2 ? 0 : own;
      visit(joint(j).child, base + (counts(j) ? 1 : 0), counts(j) ? joint(j).child : end);
    }
  };
  visit(armRoot_, 0, armRoot_);
  return ends;
}

// The link that ends the chain with the most state joints from the arm root (the first met,
// depth-first, on a tie), fingers not counted.
int RobotBuilder::longestChainEnd() const {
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
