// Where the robot touches the ground: explicit points, named wheels or detected ones, in
// counterclockwise order, and frame M on them.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ground_points.hpp"
#include "robot_builder.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover::detail {
namespace {

constexpr double kGroundBand = 0.02;  // m: contacts this close to the lowest one touch the ground
constexpr double kFlatBand = 1e-3;  // m: a body's points this close to its lowest are its contacts

Contact contactAt(std::string link, double radius, const Vec3& point) {
  Contact contact;
  contact.link = std::move(link);
  contact.radius = radius;
  contact.point = point;
  return contact;
}

}  // namespace

// The support polygon's corners: explicit points, named wheels or wheels found on the ground.
void RobotBuilder::chooseContacts() {
  const Vec3 down = -Vec3::UnitZ();
  if (profile_ && profile_->supportPolygon) {
    for (const Vec3& point : *profile_->supportPolygon)
      contacts_.push_back(contactAt("", 0.0, point));
    nameContactsFromProfile();
    polygonFile_ = profileFile();
    polygonElement_ = "support_polygon";
    return;
  }
  if (profile_ && profile_->wheels) {
    const WheelsEntry& wheels = *profile_->wheels;
    if (wheels.links.size() < 3)
      failInProfile(ErrorKind::NoSupportPolygon, "wheels.links",
                    "a support polygon needs at least 3 wheels");
    for (std::size_t i = 0; i < wheels.links.size(); ++i) {
      const int index = robot_.linkIndex.at(wheels.links[i]);
      const std::optional<double> radius = wheels.radius ? wheels.radius : link(index).roundRadius;
      if (!radius) {
        failInProfile(ErrorKind::Structure, "wheels.links[" + std::to_string(i) + "]",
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
  detectContacts();
}

// The profile's contact_names, in the order its wheels or support_polygon list the contacts.
void RobotBuilder::nameContactsFromProfile() {
  if (!profile_->contactNames) return;
  for (std::size_t i = 0; i < contacts_.size(); ++i)
    contacts_[i].name = (*profile_->contactNames)[i];
}

namespace {

// A continuous or revolute joint is crossed towards the ground when what hangs below it moves
// by at most `budget` more such joints and nothing else (a swivel carries one wheel joint).
bool passiveBelow(const UrdfRobot& robot, int linkIndex, int budget) {
  for (int j : robot.links[linkIndex].childJoints) {
    const UrdfJoint& joint = robot.joints[j];
    if (joint.kind == UrdfJointKind::Fixed) {
      if (!passiveBelow(robot, joint.child, budget)) return false;
    } else if (joint.kind == UrdfJointKind::Continuous || joint.kind == UrdfJointKind::Revolute) {
      if (budget == 0 || !passiveBelow(robot, joint.child, budget - 1)) return false;
    } else {
      return false;
    }
  }
  return true;
}

const char* shapeName(VisualGeometry::Kind kind) {
  switch (kind) {
    case VisualGeometry::Kind::Mesh:
      return "mesh";
    case VisualGeometry::Kind::Box:
      return "box";
    case VisualGeometry::Kind::Cylinder:
      return "cylinder";
    case VisualGeometry::Kind::Sphere:
      return "sphere";
  }
  return "shape";
}

}  // namespace

// Links that may touch the ground: the platform, what is fixed to it, and what hangs below a
// wheel (continuous, axis not vertical), a swivel (continuous, vertical) or a steering joint
// (revolute, vertical, carrying a wheel), each with the joints above it.
void RobotBuilder::collectGroundLinks(int linkIndex, GroundPath path,
                                      std::vector<GroundPath>& out) {
  path.link = linkIndex;
  out.push_back(path);
  for (int j : link(linkIndex).childJoints) {
    const UrdfJoint& source = joint(j);
    GroundPath below = path;
    if (source.kind != UrdfJointKind::Fixed) {
      const bool rotates =
          source.kind == UrdfJointKind::Continuous || source.kind == UrdfJointKind::Revolute;
      if (!rotates || !passiveBelow(robot_, source.child, path.wheel < 0 ? 1 : 0)) continue;
      const Vec3 axis = inPlatform(source.child).rotation * source.axis.normalized();
      const bool vertical = std::abs(axis.z()) > 0.9;
      if (source.kind == UrdfJointKind::Revolute && !vertical) continue;
      if (vertical && (path.swivel >= 0 || path.wheel >= 0)) continue;
      (vertical ? below.swivel : below.wheel) = j;
      below.joints.push_back(j);
    }
    collectGroundLinks(source.child, below, out);
  }
}

// Contacts: the lowest points of the collision geometry (visual when a link has none) of
// every link that may touch the ground, where they lie within kGroundBand of the lowest.
void RobotBuilder::detectContacts() {
  std::vector<GroundPath> paths;
  collectGroundLinks(robot_.root, GroundPath{}, paths);  // a wheel on the arm is refused later
  struct Candidate {
    Contact contact;
    const GroundPath* path;
  };
  std::vector<Candidate> candidates;
  for (const GroundPath& path : paths) {
    const UrdfLink& l = link(path.link);
    const Pose frame = inPlatform(path.link);
    for (const VisualGeometry& shape : l.collisions.empty() ? l.visuals : l.collisions) {
      for (const Vec3& point : lowestPoints(shape, frame, kFlatBand)) {
        // A round wheel's radius as written; otherwise its origin's height above the contact.
        const bool round = shape.kind == VisualGeometry::Kind::Cylinder ||
                           shape.kind == VisualGeometry::Kind::Sphere;
        Contact c =
            contactAt(l.name, round ? shape.radius : frame.translation.z() - point.z(), point);
        c.source = groundSource(path, shapeName(shape.kind));
        candidates.push_back({c, &path});
      }
    }
  }
  double lowest = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates) lowest = std::min(lowest, c.contact.point.z());
  bool wheelOnGround = false;
  for (const Candidate& c : candidates) {
    if (c.contact.point.z() > lowest + kGroundBand) continue;
    const bool repeated =
        std::any_of(contacts_.begin(), contacts_.end(), [&](const Contact& other) {
          return (other.point - c.contact.point).head<2>().norm() < kFlatBand;
        });
    if (repeated) continue;
    contacts_.push_back(c.contact);
    wheelLinks_.push_back(c.path->link);
    for (int j : c.path->joints) groundJoints_.push_back(j);
    wheelOnGround = wheelOnGround || c.path->wheel >= 0;
  }
  const std::string profileHint = "; name them (wheels), give a support_polygon in " +
                                  profileForHints() +
                                  ", or stand the robot on a base plate (--base-plate)";
  if (!wheelOnGround) {
    throw ModelError(ErrorKind::NoSupportPolygon, urdfFile(), "wheels",
                     "no link on a continuous joint reaches the ground" + profileHint);
  }
  if (contacts_.size() < 3) {
    throw ModelError(ErrorKind::NoSupportPolygon, urdfFile(), "wheels",
                     std::to_string(contacts_.size()) +
                         " contact(s) reach the ground, a support polygon needs 3" + profileHint);
  }
  polygonFile_ = urdfFile();
  polygonElement_ = "wheels";
  orderContactsCounterclockwise();
  std::string sentence =
      "contacts: " + std::to_string(contacts_.size()) + " points reach the ground:";
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    sentence += (i == 0 ? " " : ", ") + inQuotes(contacts_[i].link) + " at " +
                formatted(contacts_[i].point) + " (" + contacts_[i].source + ")";
  }
  noteDetected(sentence);
}

// Where a contact comes from, for `detected`.
std::string RobotBuilder::groundSource(const GroundPath& path, const char* shape) const {
  std::string source;
  if (path.wheel >= 0 && path.swivel >= 0 && joint(path.swivel).kind == UrdfJointKind::Revolute) {
    source = "steered wheel on " + inQuotes(joint(path.wheel).name) + ", steering joint " +
             inQuotes(joint(path.swivel).name) + " at its current angle";
  } else if (path.wheel >= 0 && path.swivel >= 0) {
    source = "caster wheel on " + inQuotes(joint(path.wheel).name) + " below swivel " +
             inQuotes(joint(path.swivel).name) + ", at its current offset";
  } else if (path.wheel >= 0) {
    source = "wheel on continuous joint " + inQuotes(joint(path.wheel).name);
  } else if (path.swivel >= 0) {
    source = "caster on swivel " + inQuotes(joint(path.swivel).name) + ", at its current offset";
  } else if (path.link == platform_) {
    source = "the platform's own geometry";
  } else {
    source = "fixed to the platform";
  }
  return source + ", " + shape;
}

// Sorted counterclockwise by angle about their mean, seen from above in frame M's axes,
// starting from the first one listed (so a profile's order names the axes). A contact on an
// edge of, or inside, the others' hull (a six-wheeler's middle wheels) stays a wheel but is
// no corner of the support polygon.
void RobotBuilder::orderContactsCounterclockwise() {
  const Mat3 mAxes = (profile_ && profile_->frameM) ? profile_->frameM->rotation : Mat3::Identity();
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

// A contact inside, or on an edge of, the others' hull is no corner (geometry.hpp's hull).
void RobotBuilder::markHullCorners(const Mat3& mAxes) {
  std::vector<Vec2> planar;
  for (const Contact& c : contacts_) planar.push_back((mAxes.transpose() * c.point).head<2>());
  for (Contact& c : contacts_) c.onHull = false;
  for (int corner : convexHull(planar)) contacts_[static_cast<std::size_t>(corner)].onHull = true;
}

// Frame M: given, or on the contacts' plane at their area centroid with the platform's axes.
void RobotBuilder::chooseFrameM() {
  if (profile_ && profile_->frameM) {
    platformToM_ = *profile_->frameM;
    return;
  }
  std::vector<Vec2> corners;
  double meanHeight = 0.0;
  for (const Contact& c : contacts_) {
    if (c.onHull) corners.push_back(c.point.head<2>());
  }
  for (const Contact& c : contacts_) {
    if (c.onHull) meanHeight += c.point.z() / static_cast<double>(corners.size());
  }
  if (std::abs(signedArea(corners)) < 0.5e-12) {
    throw ModelError(ErrorKind::NoSupportPolygon, polygonFile_, polygonElement_,
                     "the contact points enclose no area");
  }
  const Vec2 area = areaCentroid(corners);
  const Vec3 centroid(area.x(), area.y(), meanHeight);
  platformToM_.translation = centroid;
  const std::string& platformName = link(platform_).name;
  noteDetected("frame M: origin at the area centroid of the contacts, " + formatted(centroid) +
               " in " + inQuotes(platformName) + ", axes of " + inQuotes(platformName));
}

}  // namespace tipover::detail
