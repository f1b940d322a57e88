// From the URDF tree and the profile to the Model: choose the platform, wheels, arm and tool
// (or detect them, docs/profile-format.md), then collapse every link into the rigid body it
// rides on.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

#include "loader_internal.hpp"

namespace tipover {

ModelError::ModelError(std::string file, std::string element, const std::string& problem)
    : std::runtime_error(file + ": " + (element.empty() ? std::string() : element + ": ") +
                         problem),
      file_(std::move(file)),
      element_(std::move(element)) {}

namespace detail {
namespace {

constexpr int kPlatformBody = -1;
constexpr int kArmRootBody = 0;
constexpr double kGroundBand =
    0.02;  // m: wheels whose lowest point is this close to the lowest one
constexpr double kDefaultJointGain = 1e-4;

std::string inQuotes(const std::string& name) { return "'" + name + "'"; }

std::string formatted(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string formatted(const Vec3& v) {
  return "(" + formatted(v.x()) + ", " + formatted(v.y()) + ", " + formatted(v.z()) + ")";
}

bool isActuated(UrdfJointKind kind) {
  return kind == UrdfJointKind::Revolute || kind == UrdfJointKind::Continuous ||
         kind == UrdfJointKind::Prismatic;
}

// A point where the robot touches the ground, in the platform link's frame.
struct Contact {
  std::string link;  // empty for an explicit polygon vertex
  double radius = 0.0;
  Vec3 point = Vec3::Zero();
  bool onHull = true;  // a corner of the support polygon
  std::string name;    // the profile's contact_names entry; empty: numbered in polygon order
};

Contact contactAt(std::string link, double radius, const Vec3& point) {
  Contact contact;
  contact.link = std::move(link);
  contact.radius = radius;
  contact.point = point;
  return contact;
}

class RobotBuilder {
 public:
  RobotBuilder(UrdfRobot robot, std::optional<Profile> profile, LoadedRobot& result)
      : robot_(std::move(robot)), profile_(std::move(profile)), result_(result) {}

  void build() {
    computeLinkPoses();
    choosePlatform();
    chooseContacts();
    chooseArm();
    assignBodies();
    checkContactsRideOnPlatform();
    chooseTool();
    chooseFrameM();
    fillModel();
    fillDescription();
  }

 private:
  const std::string& urdfFile() const { return robot_.file; }
  const std::string& profileFile() const { return profile_->file; }
  [[noreturn]] void failInProfile(const std::string& key, const std::string& problem) const {
    throw ModelError(profileFile(), key, problem);
  }
  void noteDetected(const std::string& sentence) { result_.detected.push_back(sentence); }
  const UrdfLink& link(int index) const { return robot_.links[index]; }
  int linkCount() const { return static_cast<int>(robot_.links.size()); }
  const UrdfJoint& joint(int index) const { return robot_.joints[index]; }
  Pose inPlatform(int linkIndex) const {
    return linkInRoot_[platform_].inverse().compose(linkInRoot_[linkIndex]);
  }
  int armIndexOf(int jointIndex) const {
    const auto found = std::find(arm_.begin(), arm_.end(), jointIndex);
    return found == arm_.end() ? -1 : static_cast<int>(found - arm_.begin());
  }

  // Every link frame at q = 0 in the root link's frame.
  void computeLinkPoses() {
    linkInRoot_.assign(robot_.links.size(), Pose{});
    std::function<void(int)> visit = [&](int linkIndex) {
      for (int j : link(linkIndex).childJoints) {
        linkInRoot_[joint(j).child] = linkInRoot_[linkIndex].compose(joint(j).origin);
        visit(joint(j).child);
      }
    };
    visit(robot_.root);
  }

  void choosePlatform() {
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

  // The support polygon's corners: explicit points, named wheels or wheels found on the ground.
  void chooseContacts() {
    const Vec3 down = -Vec3::UnitZ();
    if (profile_ && profile_->supportPolygon) {
      for (const Vec3& point : *profile_->supportPolygon) contacts_.push_back(contactAt("", 0.0, point));
      nameContactsFromProfile();
      polygonFile_ = profileFile();
      polygonElement_ = "support_polygon";
      return;
    }
    if (profile_ && profile_->wheels) {
      const WheelsEntry& wheels = *profile_->wheels;
      if (wheels.links.size() < 3)
        failInProfile("wheels.links", "a support polygon needs at least 3 wheels");
      for (std::size_t i = 0; i < wheels.links.size(); ++i) {
        const int index = robot_.linkIndex.at(wheels.links[i]);
        const std::optional<double> radius =
            wheels.radius ? wheels.radius : link(index).roundRadius;
        if (!radius) {
          failInProfile(
              "wheels.links[" + std::to_string(i) + "]",
              "link " + inQuotes(link(index).name) +
                  " has no cylinder or sphere to take the radius from; give wheels.radius");
        }
        contacts_.push_back(
            contactAt(link(index).name, *radius, inPlatform(index).translation + *radius * down));
        wheelLinks_.push_back(index);
      }
      nameContactsFromProfile();
      polygonFile_ = profileFile();
      polygonElement_ = "wheels";
      orderContactsCounterclockwise();
      return;
    }
    detectWheels(down);
  }

  // The profile's contact_names, in the order its wheels or support_polygon list the contacts.
  void nameContactsFromProfile() {
    if (!profile_->contactNames) return;
    for (std::size_t i = 0; i < contacts_.size(); ++i) contacts_[i].name = (*profile_->contactNames)[i];
  }

  // Wheels: links on continuous joints whose lowest point is near the lowest of them all.
  void detectWheels(const Vec3& down) {
    std::vector<Contact> candidates;
    std::vector<int> candidateLinks;
    for (const UrdfJoint& j : robot_.joints) {
      if (j.kind != UrdfJointKind::Continuous || !link(j.child).roundRadius) continue;
      const double radius = *link(j.child).roundRadius;
      candidates.push_back(
          contactAt(link(j.child).name, radius, inPlatform(j.child).translation + radius * down));
      candidateLinks.push_back(j.child);
    }
    const std::string profileHint =
        "; name them (wheels), give a support_polygon in " + profileForHints() +
        ", or stand the robot on a base plate (--base-plate)";
    if (candidates.empty()) {
      throw NoGroundContactError(
          urdfFile(), "wheels",
          "no continuous joint carries a link with a cylinder or sphere to roll on" + profileHint);
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (const Contact& c : candidates) lowest = std::min(lowest, c.point.z());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (candidates[i].point.z() <= lowest + kGroundBand) {
        contacts_.push_back(candidates[i]);
        wheelLinks_.push_back(candidateLinks[i]);
      }
    }
    if (contacts_.size() < 3) {
      throw NoGroundContactError(urdfFile(), "wheels",
                       std::to_string(contacts_.size()) +
                           " wheel(s) reach the ground, a support polygon needs 3" + profileHint);
    }
    polygonFile_ = urdfFile();
    polygonElement_ = "wheels";
    orderContactsCounterclockwise();
    std::string sentence = "wheels: " + std::to_string(contacts_.size()) +
                           " links on continuous joints reach the ground:";
    for (std::size_t i = 0; i < contacts_.size(); ++i) {
      sentence += (i == 0 ? " " : ", ") + inQuotes(contacts_[i].link) + " (radius " +
                  formatted(contacts_[i].radius) + " m)";
    }
    noteDetected(sentence);
  }

  // Sorted counterclockwise by angle about their mean, seen from above in frame M's axes,
  // starting from the first one listed (so a profile's order names the axes). A contact on an
  // edge of, or inside, the others' hull (a six-wheeler's middle wheels) stays a wheel but is
  // no corner of the support polygon.
  void orderContactsCounterclockwise() {
    const Mat3 mAxes =
        (profile_ && profile_->frameM) ? profile_->frameM->rotation : Mat3::Identity();
    Vec3 mean = Vec3::Zero();
    for (const Contact& c : contacts_) mean += c.point / static_cast<double>(contacts_.size());
    auto angle = [&](const Contact& c) {
      const Vec3 inM = mAxes.transpose() * (c.point - mean);
      return std::atan2(inM.y(), inM.x());
    };
    std::vector<std::size_t> order(contacts_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return angle(contacts_[a]) < angle(contacts_[b]);
    });
    std::vector<Contact> sorted;
    std::vector<int> sortedLinks;
    std::rotate(order.begin(), std::find(order.begin(), order.end(), std::size_t{0}), order.end());
    for (std::size_t i : order) {
      sorted.push_back(contacts_[i]);
      sortedLinks.push_back(wheelLinks_[i]);
    }
    contacts_ = sorted;
    wheelLinks_ = sortedLinks;
    markHullCorners(mAxes);
  }

  // Drops, one at a time, every corner where the boundary does not turn left.
  void markHullCorners(const Mat3& mAxes) {
    std::vector<std::size_t> corners(contacts_.size());
    for (std::size_t i = 0; i < corners.size(); ++i) corners[i] = i;
    auto planar = [&](std::size_t i) { return (mAxes.transpose() * contacts_[i].point).head<2>().eval(); };
    for (bool dropped = true; dropped && corners.size() > 3;) {
      dropped = false;
      for (std::size_t k = 0; k < corners.size(); ++k) {
        const Vec2 a = planar(corners[(k + corners.size() - 1) % corners.size()]);
        const Vec2 b = planar(corners[k]);
        const Vec2 c = planar(corners[(k + 1) % corners.size()]);
        const Vec2 ab = b - a, bc = c - b;
        if (ab.x() * bc.y() - ab.y() * bc.x() <= 1e-9 * ab.norm() * bc.norm()) {
          contacts_[corners[k]].onHull = false;
          corners.erase(corners.begin() + static_cast<std::ptrdiff_t>(k));
          dropped = true;
          break;
        }
      }
    }
  }

  void chooseArm() {
    if (profile_ && profile_->armJoints) {
      const std::vector<std::string>& names = *profile_->armJoints;
      for (std::size_t i = 0; i < names.size(); ++i) {
        const int index = robot_.jointIndex.at(names[i]);
        if (!isActuated(joint(index).kind)) {
          failInProfile(
              "arm_joints[" + std::to_string(i) + "]",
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
        result_.warnings.push_back(
            {urdfFile(), "joint " + inQuotes(j.name),
             std::string(j.kind == UrdfJointKind::Floating ? "floating" : "planar") +
                 " joint held at its zero pose (treated as fixed)"});
      }
    }
  }

  // Each arm joint hangs below the previous one, through joints outside the arm only.
  void checkArmIsOneChain() {
    for (std::size_t i = 1; i < arm_.size(); ++i) {
      const int previousChild = joint(arm_[i - 1]).child;
      for (int l = joint(arm_[i]).parent; l != previousChild;) {
        const int j = link(l).parentJoint;
        if (j < 0 || armIndexOf(j) >= 0) {
          failInProfile("arm_joints[" + std::to_string(i) + "]",
                        "joint " + inQuotes(joint(arm_[i]).name) +
                            " does not hang below the previous arm joint " +
                            inQuotes(joint(arm_[i - 1]).name) + " in " + fileName(urdfFile()));
        }
        l = joint(j).parent;
      }
    }
  }

  // The longest chain of moving joints from the root to a leaf, wheels excluded; ties go to
  // the chain met first (depth-first, children in document order).
  void detectArm() {
    std::vector<int> path;
    const auto moves = [&](int j) {
      return isActuated(joint(j).kind) &&
             std::find(wheelLinks_.begin(), wheelLinks_.end(), joint(j).child) == wheelLinks_.end();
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
          urdfFile(), "arm_joints",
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
  void assignBodies() {
    armRoot_ = joint(arm_.front()).parent;
    for (int l = platform_; link(l).parentJoint >= 0; l = joint(link(l).parentJoint).parent) {
      if (const int i = armIndexOf(link(l).parentJoint); i >= 0) {
        throw ModelError(profile_ ? profileFile() : urdfFile(), "platform_link",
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

  void checkContactsRideOnPlatform() {
    for (std::size_t i = 0; i < wheelLinks_.size(); ++i) {
      const int body = bodyOf_[wheelLinks_[i]];
      if (body > kArmRootBody) {
        throw ModelError(polygonFile_, polygonElement_,
                         "wheel link " + inQuotes(link(wheelLinks_[i]).name) +
                             " moves with arm joint " + inQuotes(joint(arm_[body - 1]).name));
      }
    }
  }

  void chooseTool() {
    const int lastBody = static_cast<int>(arm_.size());
    const std::string& lastJoint = joint(arm_.back()).name;
    if (profile_ && profile_->toolLink) {
      tool_ = robot_.linkIndex.at(*profile_->toolLink);
      if (bodyOf_[tool_] != lastBody) {
        failInProfile("tool_link", "link " + inQuotes(*profile_->toolLink) +
                                       " does not ride on the last arm joint " +
                                       inQuotes(lastJoint));
      }
      return;
    }
    // ROS-Industrial's all-zero tool frame, often prefixed ("ur5_arm_tool0").
    for (int l = 0; l < linkCount(); ++l) {
      const std::string& name = link(l).name;
      if (bodyOf_[l] == lastBody && name.size() >= 5 && name.ends_with("tool0")) {
        tool_ = l;
        noteDetected("tool: " + inQuotes(name) + ", riding on the last arm joint " + inQuotes(lastJoint));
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

  // Frame M: given, or on the contacts' plane at their area centroid with the platform's axes.
  void chooseFrameM() {
    if (profile_ && profile_->frameM) {
      platformToM_ = *profile_->frameM;
      return;
    }
    double twiceArea = 0.0;
    Vec3 centroid = Vec3::Zero();
    double meanHeight = 0.0;
    std::vector<Vec3> corners;
    for (const Contact& c : contacts_) {
      if (c.onHull) corners.push_back(c.point);
    }
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Vec3& a = corners[i];
      const Vec3& b = corners[(i + 1) % corners.size()];
      const double cross = a.x() * b.y() - b.x() * a.y();
      twiceArea += cross;
      centroid.x() += (a.x() + b.x()) * cross;
      centroid.y() += (a.y() + b.y()) * cross;
      meanHeight += a.z() / static_cast<double>(corners.size());
    }
    if (std::abs(twiceArea) < 1e-12)
      throw ModelError(polygonFile_, polygonElement_, "the contact points enclose no area");
    centroid /= 3.0 * twiceArea;
    centroid.z() = meanHeight;
    platformToM_.translation = centroid;
    const std::string& platformName = link(platform_).name;
    noteDetected("frame M: origin at the area centroid of the contacts, " + formatted(centroid) +
                 " in " + inQuotes(platformName) + ", axes of " + inQuotes(platformName));
  }

  // The frame each body's inertia and children are expressed in, as placed in the root frame.
  Pose bodyFrame(int body) const {
    if (body == kPlatformBody) return linkInRoot_[platform_].compose(platformToM_);
    if (body == kArmRootBody) return linkInRoot_[armRoot_];
    return linkInRoot_[joint(arm_[body - 1]).child];
  }
  Pose inBody(int body, int linkIndex) const {
    return bodyFrame(body).inverse().compose(linkInRoot_[linkIndex]);
  }

  void fillModel() {
    Model& model = result_.model;
    const int n = static_cast<int>(arm_.size());
    model.name = robot_.name;
    model.platformLink = link(platform_).name;
    model.armRootLink = link(armRoot_).name;
    model.toolLink = link(tool_).name;

    // Frames.
    model.platformToM = platformToM_;
    const Pose armRootInM = inBody(kPlatformBody, armRoot_);
    model.originR = armRootInM.translation;
    model.armRootRotation = armRootInM.rotation;
    model.toolInLastBody = inBody(n, tool_);

    // Mass properties: each link added to the body it rides on, in that body's frame.
    model.armBodies.assign(n, RigidBodyInertia{});
    for (int l = 0; l < linkCount(); ++l) {
      if (!link(l).hasInertial) continue;
      const int body = bodyOf_[l];
      const RigidBodyInertia inertia = link(l).inertia.expressedIn(inBody(body, l));
      RigidBodyInertia& total = body == kPlatformBody  ? model.platform
                                : body == kArmRootBody ? model.armRoot
                                                       : model.armBodies[body - 1];
      total = total.combinedWith(inertia);
    }

    // Arm joints at q = 0 in the frame of the body before them.
    for (int i = 0; i < n; ++i) model.joints.push_back(armJoint(i));
    applyProfileLimits(model);

    // Contacts in frame M.
    const Pose mInPlatform = platformToM_.inverse();
    for (const Contact& c : contacts_) {
      const Vec3 contact = mInPlatform.apply(c.point);
      model.wheels.push_back({c.link, c.radius, contact});
      if (c.onHull) {
        model.polygon.push_back(contact.head<2>());
        if (!c.name.empty()) model.contactNames.push_back(c.name);
      }
    }

    // Parameters of the avoidance.
    model.avoidance.jointGains.assign(n, kDefaultJointGain);
    if (profile_) {
      if (profile_->payload) model.defaultPayload = *profile_->payload;
      if (profile_->margins) model.margins = *profile_->margins;
      if (profile_->jointGains) model.avoidance.jointGains = perJoint(*profile_->jointGains, n);
      if (profile_->platformGains) model.avoidance.platformGains = *profile_->platformGains;
      if (profile_->platformVelocityLimits) {
        model.avoidance.platformVelocityMin = profile_->platformVelocityLimits->first;
        model.avoidance.platformVelocityMax = profile_->platformVelocityLimits->second;
      }
      if (profile_->terrain) model.terrain = *profile_->terrain;
    }

    // finalizeModel's polygon messages start with "support polygon": name where it came from.
    try {
      finalizeModel(model);
    } catch (const std::invalid_argument& e) {
      const std::string problem = e.what();
      if (problem.rfind("support polygon", 0) == 0)
        throw ModelError(polygonFile_, polygonElement_, problem);
      throw ModelError(profile_ ? profileFile() : urdfFile(), "model", problem);
    }
  }

  ArmJoint armJoint(int i) const {
    const UrdfJoint& source = joint(arm_[i]);
    const std::string element = "joint " + inQuotes(source.name);
    ArmJoint result;
    result.name = source.name;
    result.type =
        source.kind == UrdfJointKind::Prismatic ? JointType::Prismatic : JointType::Revolute;
    result.parentToJoint = inBody(i == 0 ? kArmRootBody : i, source.child);
    if (source.axis.norm() < 1e-9) throw ModelError(urdfFile(), element, "<axis> has zero length");
    result.axis = source.axis.normalized();
    if (source.kind != UrdfJointKind::Continuous && source.hasLimits) {
      if (source.lower > source.upper)
        throw ModelError(urdfFile(), element, "<limit> lower is above upper");
      result.lowerLimit = source.lower;
      result.upperLimit = source.upper;
    }
    if (source.velocity > 0.0) result.velocityLimit = source.velocity;
    if (source.effort > 0.0) result.effortLimit = source.effort;
    return result;
  }

  void applyProfileLimits(Model& model) {
    if (!profile_) return;
    const std::size_t n = model.joints.size();
    if (profile_->jointLimits) {
      if (profile_->jointLimits->size() != n) {
        failInProfile("joint_limits", std::to_string(profile_->jointLimits->size()) +
                                          " entries for " + std::to_string(n) + " arm joints");
      }
      for (std::size_t i = 0; i < n; ++i) {
        model.joints[i].lowerLimit = (*profile_->jointLimits)[i].first;
        model.joints[i].upperLimit = (*profile_->jointLimits)[i].second;
      }
    }
    if (profile_->jointRateLimits) {
      const std::vector<double> rates = perJoint(*profile_->jointRateLimits, static_cast<int>(n));
      for (std::size_t i = 0; i < n; ++i) model.joints[i].velocityLimit = rates[i];
    }
  }

  std::vector<double> perJoint(const PerJointValues& values, int n) const {
    if (values.single) return std::vector<double>(n, values.values.front());
    if (static_cast<int>(values.values.size()) != n) {
      failInProfile(values.key, std::to_string(values.values.size()) + " values for " +
                                    std::to_string(n) + " arm joints");
    }
    return values.values;
  }

  void fillDescription() {
    for (int l = 0; l < linkCount(); ++l) {
      const int body = bodyOf_[l];
      result_.description.links.push_back({link(l).name, body, inBody(body, l), link(l).visuals});
    }
  }

  // The profile a message advises to edit: the one in use, else the one beside the URDF.
  std::string profileForHints() const {
    if (profile_) return fileName(profileFile());
    return std::filesystem::path(urdfFile()).stem().string() + ".profile.json";
  }

  UrdfRobot robot_;
  std::optional<Profile> profile_;
  LoadedRobot& result_;

  std::vector<Pose> linkInRoot_;
  int platform_ = -1;
  int armRoot_ = -1;
  int tool_ = -1;
  std::vector<int> arm_;           // joint indices, root to tip
  std::vector<int> bodyOf_;        // per link
  std::vector<Contact> contacts_;  // polygon order
  std::vector<int> wheelLinks_;    // parallel to contacts_, empty for an explicit polygon
  std::string polygonFile_;
  std::string polygonElement_;
  Pose platformToM_;
};

}  // namespace

void buildRobot(UrdfRobot robot, std::optional<Profile> profile, LoadedRobot& result) {
  RobotBuilder(std::move(robot), std::move(profile), result).build();
}

}  // namespace detail

}  // namespace tipover
