#include "tipover/core/model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tipover {
namespace {

// Inertia about a point displaced by d from the COM (parallel-axis theorem).
Mat3 parallelAxisTerm(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) fail(what + " is not a finite number");
}

void requireFinite(const Eigen::MatrixXd& value, const std::string& what) {
  if (!value.allFinite()) fail(what + " has a value that is not a finite number");
}

void checkInertia(const RigidBodyInertia& body, const std::string& what) {
  requireFinite(body.mass, what + " mass");
  if (body.mass < 0.0) fail(what + " mass is negative");
  requireFinite(body.com, what + " COM");
  requireFinite(body.inertiaAboutCom, what + " inertia");
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Fills the polygon-derived fields after checking that the polygon is strictly convex and
// counterclockwise seen from above (+z of frame M).
void finalizePolygon(Model& model) {
  const auto& polygon = model.polygon;
  const int n = static_cast<int>(polygon.size());
  if (n < 3) fail("support polygon has " + std::to_string(n) + " vertices, needs at least 3");
  if (!model.contactNames.empty() && static_cast<int>(model.contactNames.size()) != n) {
    fail("support polygon has " + std::to_string(n) + " vertices but " +
         std::to_string(model.contactNames.size()) + " contact names");
  }
  for (int i = 0; i < n; ++i) requireFinite(polygon[i], "support polygon vertex " + std::to_string(i));

  double twiceArea = 0.0;
  Vec2 weighted = Vec2::Zero();
  model.axisDirections.resize(n);
  for (int i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const Vec2& c = polygon[(i + 2) % n];
    const double edgeLength = (b - a).norm();
    if (edgeLength < 1e-9) {
      fail("support polygon vertices " + std::to_string(i) + " and " +
           std::to_string((i + 1) % n) + " coincide");
    }
    // Every turn must be to the left for a convex counterclockwise polygon.
    if (cross2(b - a, c - b) <= 1e-12 * edgeLength * (c - b).norm()) {
      fail("support polygon is not strictly convex and counterclockwise at vertex " +
           std::to_string((i + 1) % n));
    }
    model.axisDirections[i] = (b - a) / edgeLength;  // Eq. 31
    const double cross = cross2(a, b);
    twiceArea += cross;
    weighted += cross * (a + b);
  }
  // A polygon that winds more than once turns left everywhere too; its signed area betrays it.
  double turning = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& o1 = model.axisDirections[i];
    const Vec2& o2 = model.axisDirections[(i + 1) % n];
    turning += std::atan2(cross2(o1, o2), o1.dot(o2));
  }
  if (std::abs(turning - 2.0 * M_PI) > 1e-6) fail("support polygon winds around more than once");
  model.polygonCentroid = weighted / (3.0 * twiceArea);

  // The platform's inertia about each axis line (parallel-axis theorem), for moment-height.
  model.platformInertiaAboutAxes.resize(n);
  const RigidBodyInertia& platform = model.platform;
  for (int i = 0; i < n; ++i) {
    const Vec3 axis(model.axisDirections[i].x(), model.axisDirections[i].y(), 0.0);
    const Vec3 d = platform.com - Vec3(polygon[i].x(), polygon[i].y(), 0.0);
    model.platformInertiaAboutAxes[i] = axis.dot(platform.inertiaAboutCom * axis) +
                                        platform.mass * (d - d.dot(axis) * axis).squaredNorm();
  }

  // Normal forces N (n) balancing [ΣN, Σ y N, −Σ x N] = b = [N, −M_x, −M_y]: least-norm N = Aᵀ(AAᵀ)⁻¹ b.
  Eigen::Matrix<double, 3, Eigen::Dynamic> balance(3, n);
  for (int j = 0; j < n; ++j) balance.col(j) << 1.0, polygon[j].y(), -polygon[j].x();
  const Mat3 gram = balance * balance.transpose();
  model.supportForceMap = balance.transpose() * gram.inverse();
}

// A rotation whose z column is the unit vector `axis`.
Mat3 frameWithZAlong(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = helper.cross(axis).cross(axis).normalized() * -1.0;
  Mat3 frame;
  frame << x, axis.cross(x), axis;
  return frame;
}

// Re-expresses every arm body in a frame whose z is its joint axis (B_i = C_i A_i, with C_i
// the link frame): B_{i-1} → B_i is then fixedRotation · Rz(q), or a shift along z.
void alignJointAxes(Model& model) {
  const int n = model.jointCount();
  model.axisAlignedJoints.resize(n);
  Mat3 parentAxisFrame = Mat3::Identity();  // the arm root keeps its link frame
  for (int i = 0; i < n; ++i) {
    const ArmJoint& joint = model.joints[i];
    Model::AxisAlignedJoint& aligned = model.axisAlignedJoints[i];
    aligned.axisFrameInLink = frameWithZAlong(joint.axis);
    aligned.fixedRotation =
        parentAxisFrame.transpose() * joint.parentToJoint.rotation * aligned.axisFrameInLink;
    aligned.offset = parentAxisFrame.transpose() * joint.parentToJoint.translation;
    aligned.body = model.armBodies[i].expressedIn({aligned.axisFrameInLink.transpose(), Vec3::Zero()});
    parentAxisFrame = aligned.axisFrameInLink;
  }
  model.toolInAxisFrame = Pose{parentAxisFrame.transpose(), Vec3::Zero()}.compose(model.toolInLastBody);
}

}  // namespace

RigidBodyInertia RigidBodyInertia::combinedWith(const RigidBodyInertia& other) const {
  RigidBodyInertia sum;
  sum.mass = mass + other.mass;
  if (sum.mass <= 0.0) {
    sum.com = com;
    sum.inertiaAboutCom = inertiaAboutCom + other.inertiaAboutCom;
    return sum;
  }
  sum.com = (mass * com + other.mass * other.com) / sum.mass;
  sum.inertiaAboutCom = inertiaAboutCom + parallelAxisTerm(mass, com - sum.com) +
                        other.inertiaAboutCom + parallelAxisTerm(other.mass, other.com - sum.com);
  return sum;
}

RigidBodyInertia RigidBodyInertia::expressedIn(const Pose& pose) const {
  return {mass, pose.apply(com), pose.rotation * inertiaAboutCom * pose.rotation.transpose()};
}

void finalizeModel(Model& model) {
  const int n = model.jointCount();
  if (n < 1) fail("the arm has no joints");
  if (static_cast<int>(model.armBodies.size()) != n) {
    fail("the arm has " + std::to_string(n) + " joints but " +
         std::to_string(model.armBodies.size()) + " bodies");
  }
  checkInertia(model.platform, "platform");
  checkInertia(model.armRoot, "arm root");
  for (int i = 0; i < n; ++i) {
    ArmJoint& joint = model.joints[i];
    const std::string what = "joint '" + joint.name + "'";
    checkInertia(model.armBodies[i], "body of " + what);
    requireFinite(joint.parentToJoint.rotation, what + " origin");
    requireFinite(joint.parentToJoint.translation, what + " origin");
    requireFinite(joint.axis, what + " axis");
    if (joint.axis.norm() < 1e-9) fail(what + " has a zero axis");
    joint.axis.normalize();
    if (std::isnan(joint.lowerLimit) || std::isnan(joint.upperLimit) ||
        joint.lowerLimit > joint.upperLimit) {
      fail(what + " has a lower limit above its upper limit");
    }
    if (std::isnan(joint.velocityLimit) || joint.velocityLimit <= 0.0) {
      fail(what + " velocity limit must be positive");
    }
  }
  requireFinite(model.originR, "O_R");
  requireFinite(model.armRootRotation, "arm root orientation");
  requireFinite(model.toolInLastBody.translation, "tool pose");

  if (model.avoidance.jointGains.empty()) model.avoidance.jointGains.assign(n, 1e-4);
  if (static_cast<int>(model.avoidance.jointGains.size()) != n) {
    fail("joint gains have " + std::to_string(model.avoidance.jointGains.size()) +
         " entries for " + std::to_string(n) + " joints");
  }
  for (double gain : model.avoidance.jointGains) {
    if (!(gain > 0.0) || !std::isfinite(gain)) fail("joint gains must be positive");
  }
  if (!(model.margins.tom2 < model.margins.tom1)) fail("margins need tom2 < tom1");
  requireFinite(model.margins.tom1, "tom1");
  requireFinite(model.margins.tom2, "tom2");
  if (!(model.terrain.rollingFriction >= 0.0) || !(model.terrain.tractionCoefficient > 0.0)) {
    fail("terrain needs rolling_friction >= 0 and traction_coefficient > 0");
  }
  checkInertia({model.defaultPayload.mass, model.defaultPayload.com, Mat3::Zero()}, "payload");

  finalizePolygon(model);
  alignJointAxes(model);
}

}  // namespace tipover
