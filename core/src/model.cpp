#include "tipover/core/model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <vector>

#include "tipover/core/errors.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {

bool hasEffortLimit(const ArmJoint& joint) {
  return std::isfinite(joint.effortLimit) && joint.effortLimit > 0.0;
}

double effortRatio(const ArmJoint& joint, double torque) {
  return hasEffortLimit(joint) ? std::abs(torque) / joint.effortLimit
                               : std::numeric_limits<double>::quiet_NaN();
}

const char* toString(DriveType drive) {
  switch (drive) {
    case DriveType::Differential:
      return "differential";
    case DriveType::SkidSteer:
      return "skid_steer";
    case DriveType::Omnidirectional:
      return "omnidirectional";
    case DriveType::Ackermann:
      return "ackermann";
    case DriveType::Unknown:
      break;
  }
  return "unknown";
}

CommandableVelocities commandableVelocities(DriveType drive) {
  const bool lateral = drive == DriveType::Omnidirectional || drive == DriveType::Unknown;
  return {true, lateral, true};
}
namespace {

// Inertia about a point displaced by d from the COM (parallel-axis theorem).
Mat3 parallelAxisTerm(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

[[noreturn]] void fail(ErrorKind kind, const std::string& element, const std::string& message) {
  throw DescriptionError(kind, element, message);
}

void requireFinite(double value, const std::string& element, const std::string& what) {
  if (!std::isfinite(value)) fail(ErrorKind::OutOfRange, element, what + " is not a finite number");
}

void requireFinite(const Eigen::MatrixXd& value, const std::string& element,
                   const std::string& what) {
  if (!value.allFinite()) {
    fail(ErrorKind::OutOfRange, element, what + " has a value that is not a finite number");
  }
}

void checkInertia(const RigidBodyInertia& body, const std::string& what) {
  requireFinite(body.mass, what, what + " mass");
  if (body.mass < 0.0) fail(ErrorKind::OutOfRange, what, what + " mass is negative");
  requireFinite(body.com, what, what + " COM");
  requireFinite(body.inertiaAboutCom, what, what + " inertia");
}

const char* const kPolygon = "support polygon";

// Strictly convex and counterclockwise seen from above (+z of frame M), one name per vertex.
void checkPolygon(const ModelDescription& d) {
  const int n = static_cast<int>(d.polygon.size());
  if (!d.contactNames.empty() && static_cast<int>(d.contactNames.size()) != n) {
    fail(ErrorKind::WrongType, kPolygon,
         "support polygon has " + std::to_string(n) + " vertices but " +
             std::to_string(d.contactNames.size()) + " contact names");
  }
  for (int i = 0; i < n; ++i) {
    requireFinite(d.polygon[i], kPolygon, "support polygon vertex " + std::to_string(i));
  }
  const std::optional<PolygonDefect> defect = convexCounterclockwiseDefect(d.polygon);
  if (!defect) return;
  const std::string vertex = std::to_string(defect->vertex);
  std::string message;
  switch (defect->kind) {
    case PolygonDefect::Kind::TooFewVertices:
      message = "support polygon has " + std::to_string(n) + " vertices, needs at least 3";
      break;
    case PolygonDefect::Kind::CoincidentVertices:
      message = "support polygon vertices " + vertex + " and " +
                std::to_string((defect->vertex + 1) % n) + " coincide";
      break;
    case PolygonDefect::Kind::NotConvex:
      message = "support polygon is not strictly convex and counterclockwise at vertex " + vertex;
      break;
    case PolygonDefect::Kind::WindsMoreThanOnce:
      message = "support polygon winds around more than once";
      break;
  }
  fail(ErrorKind::NoSupportPolygon, kPolygon, message);
}

void checkJoint(const ArmJoint& joint, const RigidBodyInertia& body) {
  const std::string what = "joint '" + joint.name + "'";
  checkInertia(body, "body of " + what);
  requireFinite(joint.parentToJoint.rotation, what, what + " origin");
  requireFinite(joint.parentToJoint.translation, what, what + " origin");
  requireFinite(joint.axis, what, what + " axis");
  if (joint.axis.norm() < 1e-9) fail(ErrorKind::OutOfRange, what, what + " has a zero axis");
  if (std::isnan(joint.lowerLimit) || std::isnan(joint.upperLimit) ||
      joint.lowerLimit > joint.upperLimit) {
    fail(ErrorKind::OutOfRange, what, what + " has a lower limit above its upper limit");
  }
  if (std::isnan(joint.velocityLimit) || joint.velocityLimit <= 0.0) {
    fail(ErrorKind::OutOfRange, what, what + " velocity limit must be positive");
  }
}

void checkMimic(const MimicJoint& mimic, int stateJoints) {
  const std::string what = "mimic joint '" + mimic.joint.name + "'";
  if (mimic.leader < 0 || mimic.leader >= stateJoints) {
    fail(ErrorKind::Structure, what, what + " follows no state joint");
  }
  requireFinite(mimic.multiplier, what, what + " multiplier");
  requireFinite(mimic.offset, what, what + " offset");
}

void checkDescription(const ModelDescription& d) {
  const int n = static_cast<int>(d.joints.size());
  const int tree = n + static_cast<int>(d.mimics.size());
  if (n < 1) fail(ErrorKind::Structure, "arm", "the arm has no joints");
  if (static_cast<int>(d.armBodies.size()) != tree) {
    fail(ErrorKind::WrongType, "arm",
         "the arm has " + std::to_string(tree) + " joints but " +
             std::to_string(d.armBodies.size()) + " bodies");
  }
  if (!d.parents.empty() && static_cast<int>(d.parents.size()) != tree) {
    fail(ErrorKind::WrongType, "arm",
         "the arm has " + std::to_string(tree) + " joints but " + std::to_string(d.parents.size()) +
             " parents");
  }
  if (d.parents.empty() && !d.mimics.empty()) {
    fail(ErrorKind::Structure, "arm", "mimic joints need the tree's parents");
  }
  if (d.toolBody < -1 || d.toolBody >= tree) {
    fail(ErrorKind::Structure, "tool", "the tool rides on no joint of the tree");
  }
  for (const ToolMount& tool : d.otherTools) {
    if (tool.body < 0 || tool.body >= tree)
      fail(ErrorKind::Structure, "tool '" + tool.link + "'",
           "the tool rides on no joint of the tree");
    requireFinite(tool.inBody.translation, "tool '" + tool.link + "'", "tool pose");
    if (tool.link == d.toolLink)
      fail(ErrorKind::Structure, "tool '" + tool.link + "'", "the tool is named twice");
  }
  checkInertia(d.platform, "platform");
  checkInertia(d.armRoot, "arm root");
  for (int i = 0; i < n; ++i) checkJoint(d.joints[i], d.armBodies[i]);
  for (int k = n; k < tree; ++k) {
    checkJoint(d.mimics[k - n].joint, d.armBodies[k]);
    checkMimic(d.mimics[k - n], n);
  }
  requireFinite(d.originR, "O_R", "O_R");
  requireFinite(d.armRootRotation, "arm root", "arm root orientation");
  requireFinite(d.toolInBody.translation, "tool", "tool pose");
  checkInertia({d.defaultPayload.mass, d.defaultPayload.com, Mat3::Zero()}, "payload");
  checkPolygon(d);
}

// A rotation whose z column is the unit vector `axis`.
Mat3 frameWithZAlong(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = helper.cross(axis).cross(axis).normalized() * -1.0;
  Mat3 frame;
  frame << x, axis.cross(x), axis;
  return frame;
}

// The body about its frame's origin (parallel-axis theorem for the inertia).
Model::SpatialInertia aboutOrigin(const RigidBodyInertia& body) {
  return {body.mass, body.mass * body.com,
          body.inertiaAboutCom + parallelAxisTerm(body.mass, body.com)};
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

Model::Model(ModelDescription description) : d_(std::move(description)) {
  checkDescription(d_);
  for (ArmJoint& joint : d_.joints) joint.axis.normalize();
  for (MimicJoint& mimic : d_.mimics) mimic.joint.axis.normalize();
  derivePolygonData();
  deriveTree();
  alignJointAxes();
}

void Model::derivePolygonData() {
  const auto& polygon = d_.polygon;
  const int n = axisCount();
  axisDirections_.resize(n);
  for (int i = 0; i < n; ++i) {
    axisDirections_[i] = (polygon[(i + 1) % n] - polygon[i]).normalized();  // Eq. 31
  }
  polygonCentroid_ = areaCentroid(polygon);  // Eq. 34's balanced reference point

  // The platform's inertia about each axis line (parallel-axis theorem), for moment-height.
  platformInertiaAboutAxes_.resize(n);
  const RigidBodyInertia& platform = d_.platform;
  for (int i = 0; i < n; ++i) {
    const Vec3 axis(axisDirections_[i].x(), axisDirections_[i].y(), 0.0);
    const Vec3 d = platform.com - Vec3(polygon[i].x(), polygon[i].y(), 0.0);
    platformInertiaAboutAxes_[i] = axis.dot(platform.inertiaAboutCom * axis) +
                                   platform.mass * (d - d.dot(axis) * axis).squaredNorm();
  }

  // Normal forces N (n) balancing [ΣN, Σ y N, −Σ x N] = b = [N, −M_x, −M_y]: least-norm N =
  // Aᵀ(AAᵀ)⁻¹ b.
  Eigen::Matrix<double, 3, Eigen::Dynamic> balance(3, n);
  for (int j = 0; j < n; ++j) balance.col(j) << 1.0, polygon[j].y(), -polygon[j].x();
  const Mat3 gram = balance * balance.transpose();
  supportForceMap_ = balance.transpose() * gram.inverse();
}

// The parents (a serial arm's when none are given), an order with every parent before its
// children (refusing a cycle), and the path from the arm root to the tool.
void Model::deriveTree() {
  const int tree = static_cast<int>(d_.armBodies.size());
  parents_ = d_.parents;
  if (parents_.empty()) {
    for (int k = 0; k < tree; ++k) parents_.push_back(k - 1);
  }
  std::vector<std::vector<int>> children(static_cast<std::size_t>(tree) + 1);
  for (int k = 0; k < tree; ++k) {
    const int p = parents_[static_cast<std::size_t>(k)];
    if (p < -1 || p >= tree || p == k) {
      fail(ErrorKind::Structure, "arm", "tree joint " + std::to_string(k) + " has no parent");
    }
    children[static_cast<std::size_t>(p + 1)].push_back(k);
  }
  // Depth-first from the arm root, children in index order: a serial arm stays 0, 1, ..., n−1.
  std::vector<int> stack{-1};
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    if (k >= 0) treeOrder_.push_back(k);
    const auto& below = children[static_cast<std::size_t>(k + 1)];
    stack.insert(stack.end(), below.rbegin(), below.rend());
  }
  if (static_cast<int>(treeOrder_.size()) != tree) {
    fail(ErrorKind::Structure, "arm", "the tree's parents form a cycle");
  }
  const int toolBody = d_.toolBody < 0 ? jointCount() - 1 : d_.toolBody;
  for (int k = toolBody; k >= 0; k = parents_[static_cast<std::size_t>(k)]) {
    toolPath_.insert(toolPath_.begin(), k);
  }
}

// Re-expresses every tree body in a frame whose z is its joint axis (B_k = C_k A_k, with C_k
// the link frame): B_parent → B_k is then fixedRotation · Rz(q), or a shift along z.
void Model::alignJointAxes() {
  const int n = jointCount();
  const int tree = treeJointCount();
  axisAlignedJoints_.resize(static_cast<std::size_t>(tree));
  for (int k : treeOrder_) {
    const bool mimic = k >= n;
    const ArmJoint& joint = mimic ? d_.mimics[k - n].joint : d_.joints[k];
    AxisAlignedJoint& aligned = axisAlignedJoints_[k];
    const int p = parents_[static_cast<std::size_t>(k)];
    // The arm root keeps its link frame.
    const Mat3 parentAxisFrame = p < 0 ? Mat3::Identity() : axisAlignedJoints_[p].axisFrameInLink;
    aligned.axisFrameInLink = frameWithZAlong(joint.axis);
    aligned.fixedRotation =
        parentAxisFrame.transpose() * joint.parentToJoint.rotation * aligned.axisFrameInLink;
    aligned.offset = parentAxisFrame.transpose() * joint.parentToJoint.translation;
    aligned.body = d_.armBodies[k].expressedIn({aligned.axisFrameInLink.transpose(), Vec3::Zero()});
    aligned.spatial = aboutOrigin(aligned.body);
    aligned.type = joint.type;
    aligned.parentBody = p + 1;
    aligned.stateJoint = mimic ? d_.mimics[k - n].leader : k;
    aligned.multiplier = mimic ? d_.mimics[k - n].multiplier : 1.0;
    aligned.qOffset = mimic ? d_.mimics[k - n].offset : 0.0;
  }
  armRootSpatial_ = aboutOrigin(d_.armRoot);
  const auto inAxisFrame = [&](int body, const Pose& inBody) {
    const Mat3& axisFrame = axisAlignedJoints_[static_cast<std::size_t>(body)].axisFrameInLink;
    return Pose{axisFrame.transpose(), Vec3::Zero()}.compose(inBody);
  };
  const int toolBody = d_.toolBody < 0 ? n - 1 : d_.toolBody;
  tools_.push_back({d_.toolLink, toolBody, inAxisFrame(toolBody, d_.toolInBody)});
  for (const ToolMount& tool : d_.otherTools)
    tools_.push_back({tool.link, tool.body, inAxisFrame(tool.body, tool.inBody)});
}

int Model::toolIndex(const std::string& link) const {
  for (std::size_t t = 0; t < tools_.size(); ++t)
    if (tools_[t].link == link) return static_cast<int>(t);
  return -1;
}

}  // namespace tipover
