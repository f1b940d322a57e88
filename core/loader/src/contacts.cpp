// Where the robot touches the ground: explicit points, named wheels or detected ones, in
// counterclockwise order, and frame M on them.
#include <algorithm>
#include <cmath>
#include <limits>

#include "robot_builder.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover::detail {
namespace {

constexpr double kGroundBand = 0.02;  // m: wheels whose lowest point is this close to the lowest one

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
    for (const Vec3& point : *profile_->supportPolygon) contacts_.push_back(contactAt("", 0.0, point));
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
      const std::optional<double> radius =
          wheels.radius ? wheels.radius : link(index).roundRadius;
      if (!radius) {
        failInProfile(
            ErrorKind::Structure, "wheels.links[" + std::to_string(i) + "]",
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
void RobotBuilder::nameContactsFromProfile() {
  if (!profile_->contactNames) return;
  for (std::size_t i = 0; i < contacts_.size(); ++i) contacts_[i].name = (*profile_->contactNames)[i];
}

// Wheels: links on continuous joints whose lowest point is near the lowest of them all.
void RobotBuilder::detectWheels(const Vec3& down) {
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
    throw ModelError(
        ErrorKind::NoSupportPolygon, urdfFile(), "wheels",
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
    throw ModelError(ErrorKind::NoSupportPolygon, urdfFile(), "wheels",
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
void RobotBuilder::orderContactsCounterclockwise() {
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
