#include "support/reference.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace tipover::test {
namespace {

Mat3 skewMatrix(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The vector of the antisymmetric part of `m`.
Vec3 veeOfSkewPart(const Mat3& m) {
  const Mat3 s = 0.5 * (m - m.transpose());
  return {s(2, 1), s(0, 2), s(1, 0)};
}

Mat3 yawRotation(double yaw) {
  Mat3 r;
  r << std::cos(yaw), -std::sin(yaw), 0.0, std::sin(yaw), std::cos(yaw), 0.0, 0.0, 0.0, 1.0;
  return r;
}

// Every body's frame in M and its COM in that frame, in bodiesInM's order (the platform's
// frame is M itself, a payload's is its tool frame).
struct BodyFrames {
  std::vector<Pose> frame;
  std::vector<Vec3> localCom;
};

// The state's payloads, one per tool of the description (the first tool's first).
std::vector<Payload> payloadsOf(const State& state) {
  std::vector<Payload> payloads{state.payload};
  payloads.insert(payloads.end(), state.otherPayloads.begin(), state.otherPayloads.end());
  return payloads;
}

BodyFrames bodyFrames(const Model& model, const Eigen::VectorXd& q,
                      const std::vector<Payload>& payloads) {
  const ArmPoses poses = armPoses(model, q);
  BodyFrames frames;
  frames.frame.push_back(Pose{});
  frames.localCom.push_back(model.platform().com);
  frames.frame.push_back(poses.body[0]);
  frames.localCom.push_back(model.armRoot().com);
  for (std::size_t i = 0; i < model.armBodies().size(); ++i) {
    frames.frame.push_back(poses.body[i + 1]);
    frames.localCom.push_back(model.armBodies()[i].com);
  }
  for (std::size_t t = 0; t < payloads.size(); ++t) {
    frames.frame.push_back(poses.tools[t]);
    frames.localCom.push_back(payloads[t].com);
  }
  return frames;
}

// Pose of frame M in the inertial frame that coincides with M at t = 0: yaw
// ψ(t) = ω t + ½ ω̇ t², position ∫₀ᵗ Rz(ψ(s)) (v + v̇ s) ds by 5-point Gauss–Legendre
// quadrature (exact to rounding over the few-millisecond spans used here).
Pose platformPoseAt(const PlatformMotion& motion, double t) {
  const auto yawAt = [&](double s) {
    return motion.velocity.z() * s + 0.5 * motion.acceleration.z() * s * s;
  };
  const auto velocityAt = [&](double s) {
    const Vec3 v(motion.velocity.x() + motion.acceleration.x() * s,
                 motion.velocity.y() + motion.acceleration.y() * s, 0.0);
    return Vec3(yawRotation(yawAt(s)) * v);
  };
  constexpr std::array<double, 5> nodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                           0.5384693101056831, 0.9061798459386640};
  constexpr std::array<double, 5> weights = {0.2369268850561891, 0.4786286704993665,
                                             0.5688888888888889, 0.4786286704993665,
                                             0.2369268850561891};
  Vec3 position = Vec3::Zero();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    position += 0.5 * t * weights[k] * velocityAt(0.5 * t * (1.0 + nodes[k]));
  }
  return {yawRotation(yawAt(t)), position};
}

// Body inertias about their COMs in their own frames, in bodiesInM's order (payloads: none).
std::vector<Mat3> inertiasInBodyFrames(const Model& model, std::size_t payloads) {
  std::vector<Mat3> inertia{model.platform().inertiaAboutCom, model.armRoot().inertiaAboutCom};
  for (const RigidBodyInertia& body : model.armBodies()) inertia.push_back(body.inertiaAboutCom);
  inertia.insert(inertia.end(), payloads, Mat3::Zero());
  return inertia;
}

// Every tool's wrench in frame M about `point`.
Wrench toolWrenchesAbout(const Model& model, const State& state, const Vec3& point) {
  const ArmPoses poses = armPoses(model, state.q);
  Wrench sum = toolWrenchAbout(poses.tools[0], state.toolWrench, point);
  for (std::size_t t = 0; t < state.otherToolWrenches.size(); ++t) {
    const Wrench tool = toolWrenchAbout(poses.tools[t + 1], state.otherToolWrenches[t], point);
    sum.force += tool.force;
    sum.moment += tool.moment;
  }
  return sum;
}

// Every body's COM and axes in the inertial frame (M at t = 0) at time t along the state's
// trajectory, in bodiesInM's order.
struct BodySamples {
  std::vector<Vec3> com;
  std::vector<Mat3> rotation;
};

BodySamples samplesAt(const Model& model, const State& state, double t) {
  const Eigen::VectorXd q = state.q + state.qd * t + 0.5 * state.qdd * t * t;
  const Pose platform = platformPoseAt(state.platform, t);
  const BodyFrames frames = bodyFrames(model, q, payloadsOf(state));
  BodySamples samples;
  for (std::size_t k = 0; k < frames.frame.size(); ++k) {
    const Pose world = platform.compose(frames.frame[k]);
    samples.com.push_back(world.apply(frames.localCom[k]));
    samples.rotation.push_back(world.rotation);
  }
  return samples;
}

// 5-point central stencils at spacing h: f' ≈ (f₋₂ − 8f₋₁ + 8f₁ − f₂)/12h and
// f'' ≈ (−f₋₂ + 16f₋₁ − 30f₀ + 16f₁ − f₂)/12h².
template <typename T>
T firstDifference(const T& m2, const T& m1, const T& p1, const T& p2, double h) {
  return (m2 - 8.0 * m1 + 8.0 * p1 - p2) / (12.0 * h);
}

template <typename T>
T secondDifference(const T& m2, const T& m1, const T& zero, const T& p1, const T& p2, double h) {
  return (-m2 + 16.0 * m1 - 30.0 * zero + 16.0 * p1 - p2) / (12.0 * h * h);
}

}  // namespace

Vec3 gravityInM(double slope, double heading) {
  return kGravity * Vec3(-std::sin(slope) * std::cos(heading), std::sin(slope) * std::sin(heading),
                         -std::cos(slope));
}

Pose jointMotion(const ArmJoint& joint, double q) {
  Pose motion;
  if (joint.type == JointType::Revolute) {
    const Mat3 k = skewMatrix(joint.axis);
    motion.rotation = Mat3::Identity() + std::sin(q) * k + (1.0 - std::cos(q)) * k * k;
  } else {
    motion.translation = q * joint.axis;
  }
  return motion;
}

ArmPoses armPoses(const Model& model, const Eigen::VectorXd& q) {
  // The description's plain data: tree joint k (state joints, then mimics) hangs from
  // parents[k] (−1 the arm root; none given: k − 1); a mimic's q is multiplier·q_leader + offset.
  const ModelDescription& d = model.description();
  const auto n = d.joints.size();
  const std::size_t tree = n + d.mimics.size();
  const auto parentOf = [&](std::size_t k) {
    return d.parents.empty() ? static_cast<int>(k) - 1 : d.parents[k];
  };
  const auto jointOf = [&](std::size_t k) -> const ArmJoint& {
    return k < n ? d.joints[k] : d.mimics[k - n].joint;
  };
  const auto positionOf = [&](std::size_t k) {
    if (k < n) return q[static_cast<Eigen::Index>(k)];
    const MimicJoint& mimic = d.mimics[k - n];
    return mimic.multiplier * q[mimic.leader] + mimic.offset;
  };
  ArmPoses poses;
  poses.body.assign(tree + 1, Pose{});
  std::vector<bool> done(tree + 1, false);
  poses.body[0] = Pose{model.armRootRotation(), model.originR()};
  done[0] = true;
  // Each body once its parent is placed (no order assumed; a cycle would stop the sweep).
  for (std::size_t sweep = 0; sweep < tree; ++sweep) {
    for (std::size_t k = 0; k < tree; ++k) {
      const auto parent = static_cast<std::size_t>(parentOf(k) + 1);
      if (done[k + 1] || !done[parent]) continue;
      ArmJoint joint = jointOf(k);
      joint.axis.normalize();
      poses.body[k + 1] = poses.body[parent]
                              .compose(joint.parentToJoint)
                              .compose(jointMotion(joint, positionOf(k)));
      done[k + 1] = true;
    }
  }
  const int toolBody = d.toolBody < 0 ? static_cast<int>(n) - 1 : d.toolBody;
  poses.tool = poses.body[static_cast<std::size_t>(toolBody) + 1].compose(d.toolInBody);
  poses.tools.push_back(poses.tool);
  for (const ToolMount& tool : d.otherTools)
    poses.tools.push_back(poses.body[static_cast<std::size_t>(tool.body) + 1].compose(tool.inBody));
  return poses;
}

std::vector<BodyInM> bodiesInM(const Model& model, const Eigen::VectorXd& q,
                               const Payload& payload) {
  return bodiesInM(model, q, std::vector<Payload>{payload});
}

std::vector<BodyInM> bodiesInM(const Model& model, const State& state) {
  return bodiesInM(model, state.q, payloadsOf(state));
}

std::vector<BodyInM> bodiesInM(const Model& model, const Eigen::VectorXd& q,
                               const std::vector<Payload>& payloads) {
  const BodyFrames frames = bodyFrames(model, q, payloads);
  std::vector<BodyInM> bodies;
  const auto add = [&](std::size_t index, double mass, const Mat3& inertiaInBody) {
    const Pose& frame = frames.frame[index];
    bodies.push_back({mass, frame.apply(frames.localCom[index]),
                      frame.rotation * inertiaInBody * frame.rotation.transpose(), index > 0});
  };
  add(0, model.platform().mass, model.platform().inertiaAboutCom);
  add(1, model.armRoot().mass, model.armRoot().inertiaAboutCom);
  for (std::size_t i = 0; i < model.armBodies().size(); ++i) {
    add(i + 2, model.armBodies()[i].mass, model.armBodies()[i].inertiaAboutCom);
  }
  for (std::size_t t = 0; t < payloads.size(); ++t)
    add(frames.frame.size() - payloads.size() + t, payloads[t].mass, Mat3::Zero());
  return bodies;
}

double potentialEnergy(const Model& model, const Eigen::VectorXd& q, const Payload& payload,
                       const Vec3& gravity) {
  return potentialEnergy(model, q, std::vector<Payload>{payload}, gravity);
}

double potentialEnergy(const Model& model, const Eigen::VectorXd& q,
                       const std::vector<Payload>& payloads, const Vec3& gravity) {
  double energy = 0.0;
  for (const BodyInM& body : bodiesInM(model, q, payloads))
    energy -= body.mass * gravity.dot(body.com);
  return energy;
}

double totalMass(const std::vector<BodyInM>& bodies) {
  double mass = 0.0;
  for (const BodyInM& body : bodies) mass += body.mass;
  return mass;
}

Vec3 centerOfMass(const std::vector<BodyInM>& bodies) {
  Vec3 moment = Vec3::Zero();
  for (const BodyInM& body : bodies) moment += body.mass * body.com;
  return moment / totalMass(bodies);
}

Vec3 axisDirection(const std::vector<Vec2>& polygon, int axis) {
  const Vec2& from = polygon[axis];
  const Vec2& to = polygon[(axis + 1) % polygon.size()];
  const Vec2 direction = (to - from).normalized();
  return {direction.x(), direction.y(), 0.0};
}

Vec3 axisStart(const std::vector<Vec2>& polygon, int axis) {
  return {polygon[axis].x(), polygon[axis].y(), 0.0};
}

double signedDistanceToAxis(const std::vector<Vec2>& polygon, int axis, const Vec2& point) {
  const Vec3 o = axisDirection(polygon, axis);
  const Vec2 r = point - polygon[axis];
  return o.x() * r.y() - o.y() * r.x();
}

Vec2 areaCentroid(const std::vector<Vec2>& polygon) {
  double twiceArea = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twiceArea += cross;
    weighted += cross * (a + b);
  }
  return weighted / (3.0 * twiceArea);
}

Wrench shiftedTo(const Wrench& wrench, const Vec3& from, const Vec3& to) {
  return {wrench.force, wrench.moment + (from - to).cross(wrench.force)};
}

Wrench toolWrenchAbout(const Pose& toolPose, const Vec6& toolWrench, const Vec3& point) {
  const Vec3 force = toolPose.rotation * toolWrench.head<3>();
  const Vec3 moment = toolPose.rotation * toolWrench.tail<3>();
  return shiftedTo({force, moment}, toolPose.translation, point);
}

std::vector<BodyMotion> motionsByFiniteDifferences(const Model& model, const State& state,
                                                   double step) {
  std::array<BodySamples, 5> samples;
  for (int j = 0; j < 5; ++j) samples[j] = samplesAt(model, state, (j - 2) * step);
  // ω from Ṙ Rᵀ = [ω]×, ω̇ from the antisymmetric part of R̈ Rᵀ = [ω̇]× + [ω]×².
  std::vector<BodyMotion> motions(samples[2].com.size());
  for (std::size_t k = 0; k < motions.size(); ++k) {
    const auto com = [&](int j) -> const Vec3& { return samples[j].com[k]; };
    const auto rotation = [&](int j) -> const Mat3& { return samples[j].rotation[k]; };
    motions[k].comAcceleration = secondDifference(com(0), com(1), com(2), com(3), com(4), step);
    const Mat3 rotationRate =
        firstDifference(rotation(0), rotation(1), rotation(3), rotation(4), step);
    const Mat3 rotationAcceleration =
        secondDifference(rotation(0), rotation(1), rotation(2), rotation(3), rotation(4), step);
    motions[k].omega = veeOfSkewPart(rotationRate * rotation(2).transpose());
    motions[k].omegaDot = veeOfSkewPart(rotationAcceleration * rotation(2).transpose());
  }
  return motions;
}

Wrench armMomentumRateAbout(const Model& model, const State& state, const Vec3& point,
                            double step) {
  std::array<BodySamples, 9> samples;
  for (int j = 0; j < 9; ++j) samples[j] = samplesAt(model, state, (j - 4) * step);
  const std::vector<BodyInM> bodies = bodiesInM(model, state);
  const std::vector<Mat3> inertia = inertiasInBodyFrames(model, 1 + state.otherPayloads.size());

  // Momentum L and angular momentum H about the fixed `point` at t = −2h … 2h, each body's
  // velocity and angular velocity by 5-point first differences around that instant.
  std::array<Vec3, 5> linear;
  std::array<Vec3, 5> angular;
  for (int j = 0; j < 5; ++j) {
    linear[j].setZero();
    angular[j].setZero();
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      if (!bodies[k].inArmSubtree) continue;
      const auto com = [&](int i) -> const Vec3& { return samples[j + i].com[k]; };
      const auto rotation = [&](int i) -> const Mat3& { return samples[j + i].rotation[k]; };
      const Vec3 velocity = firstDifference(com(0), com(1), com(3), com(4), step);
      const Mat3 rotationRate =
          firstDifference(rotation(0), rotation(1), rotation(3), rotation(4), step);
      const Vec3 omega = veeOfSkewPart(rotationRate * rotation(2).transpose());
      const Mat3 inertiaInWorld = rotation(2) * inertia[k] * rotation(2).transpose();
      linear[j] += bodies[k].mass * velocity;
      angular[j] += (com(2) - point).cross(bodies[k].mass * velocity) + inertiaInWorld * omega;
    }
  }
  return {firstDifference(linear[0], linear[1], linear[3], linear[4], step),
          firstDifference(angular[0], angular[1], angular[3], angular[4], step)};
}

Wrench bodyLoadsAbout(const BodyInM& body, const BodyMotion& motion, const Vec3& gravity,
                      const Vec3& point) {
  const Vec3 force = body.mass * (gravity - motion.comAcceleration);
  const Vec3 inertialMoment =
      body.inertia * motion.omegaDot + motion.omega.cross(body.inertia * motion.omega);
  return {force, (body.com - point).cross(force) - inertialMoment};
}

Wrench appliedLoadsAbout(const Model& model, const State& state,
                         const std::vector<BodyMotion>& motions, BodySelection selection,
                         const Vec3& point) {
  const Vec3 gravity = gravityInM(state.slope, state.heading);
  const std::vector<BodyInM> bodies = bodiesInM(model, state);
  Wrench sum;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const bool selected = selection == BodySelection::All ||
                          (selection == BodySelection::ArmSubtree) == bodies[k].inArmSubtree;
    if (!selected) continue;
    const Wrench loads = bodyLoadsAbout(bodies[k], motions[k], gravity, point);
    sum.force += loads.force;
    sum.moment += loads.moment;
  }
  if (selection != BodySelection::PlatformOnly) {
    const Wrench tool = toolWrenchesAbout(model, state, point);
    sum.force += tool.force;
    sum.moment += tool.moment;
  }
  return sum;
}

std::vector<double> tipOverMoments(const std::vector<Vec2>& polygon, const Wrench& aboutOriginM) {
  std::vector<double> tom;
  for (int i = 0; i < static_cast<int>(polygon.size()); ++i) {
    const Wrench aboutVertex = shiftedTo(aboutOriginM, Vec3::Zero(), axisStart(polygon, i));
    tom.push_back(axisDirection(polygon, i).dot(aboutVertex.moment));
  }
  return tom;
}

double loadScale(const Model& model, const State& state, const std::vector<BodyMotion>& motions) {
  const std::vector<BodyInM> bodies = bodiesInM(model, state);
  double scale = 0.0;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyMotion& m = motions[k];
    scale += bodies[k].mass * (kGravity + m.comAcceleration.norm()) * (1.0 + bodies[k].com.norm());
    scale += bodies[k].inertia.norm() * (m.omegaDot.norm() + m.omega.squaredNorm());
  }
  const ArmPoses poses = armPoses(model, state.q);
  for (std::size_t t = 0; t < poses.tools.size(); ++t) {
    const Vec6& wrench = t == 0 ? state.toolWrench : state.otherToolWrenches[t - 1];
    scale += wrench.head<3>().norm() * (1.0 + poses.tools[t].translation.norm()) +
             wrench.tail<3>().norm();
  }
  return scale;
}

}  // namespace tipover::test
