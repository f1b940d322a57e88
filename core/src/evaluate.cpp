#include "tipover/core/evaluate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tipover/core/elementary.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

constexpr double kGravity = 9.81;  // m/s², as in the paper (Section II.B)
// A normal load below this fraction of the robot's weight is zero to rounding: the ZMP is
// then undefined and traction lacking, whatever the sign of the noise (docs/theory.md).
constexpr double kUnloadedFraction = 1e-9;

bool groundLoaded(const Report& r) { return r.normalForce > kUnloadedFraction * r.mass * kGravity; }

// Acceleration of a point at r (frame M, fixed to the platform), components in frame M:
// O_M's acceleration plus the tangential and centripetal terms (Eqs. 15, 18).
// With ω and α along z: α × r = α (−r_y, r_x, 0) and ω × (ω × r) = −ω² (r_x, r_y, 0).
Vec3 platformPointAcceleration(const Vec3& originAcceleration, double yawRate,
                               double yawAcceleration, const Vec3& r) {
  const double omegaSquared = yawRate * yawRate;
  return originAcceleration + Vec3(-yawAcceleration * r.y() - omegaSquared * r.x(),
                                   yawAcceleration * r.x() - omegaSquared * r.y(), 0.0);
}

// Inertial acceleration of O_M in frame M: ξ̇ plus the Coriolis term ω_z × v (Eq. 18).
Vec3 platformOriginAcceleration(const PlatformMotion& motion) {
  const double wz = motion.velocity.z();
  return {motion.acceleration.x() - wz * motion.velocity.y(),
          motion.acceleration.y() + wz * motion.velocity.x(), 0.0};
}

// B_i's axes and origin in B_{i-1} at joint position q (Eqs. 2–3, axis along z of B_i).
// Forced inline: GCC keeps it a call otherwise, once per joint of every evaluation.
[[gnu::always_inline]] inline void jointTransform(const Model::AxisAlignedJoint& aligned,
                                                  JointType type, double q, Mat3& rotation,
                                                  Vec3& offset) {
  const Mat3& fixed = aligned.fixedRotation;
  offset = aligned.offset;
  if (type == JointType::Revolute) {
    const SineCosine sc = sineCosine(q);
    rotation.col(0) = sc.cos * fixed.col(0) + sc.sin * fixed.col(1);
    rotation.col(1) = sc.cos * fixed.col(1) - sc.sin * fixed.col(0);
    rotation.col(2) = fixed.col(2);
  } else {
    rotation = fixed;
    offset += q * fixed.col(2);
  }
}

// What acts on a tool's body beyond its own inertia: the payload point mass and the
// environment's wrench on the tool (Eq. 26), both in that body's frame; at every tool.
void addToolLoads(const Model& model, const State& state, Workspace& ws) {
  for (int t = 0; t < model.toolCount(); ++t) {
    const Model::Tool& mount = model.tools()[static_cast<std::size_t>(t)];
    const auto i = static_cast<std::size_t>(mount.body + 1);
    const Pose& tool = mount.inAxisFrame;
    const Vec6& wrench = toolWrenchAt(state, t);
    const Payload& payload = payloadAt(state, t);
    const Vec3 envForce = tool.rotation * wrench.head<3>();
    const Vec3 envMoment = tool.rotation * wrench.tail<3>() + tool.translation.cross(envForce);
    const Vec3 payloadCom = tool.apply(payload.com);
    const Vec3& w = ws.omega[i];
    const Vec3 payloadForce = payload.mass * (ws.accelMinusG[i] + ws.omegaDot[i].cross(payloadCom) +
                                              w.cross(w.cross(payloadCom)));
    ws.jointForce[i] += payloadForce - envForce;
    ws.jointMoment[i] += payloadCom.cross(payloadForce) - envMoment;
    ws.subtreeMass[i] += payload.mass;
    ws.subtreeMassMoment[i] += payload.mass * payloadCom;
  }
}

// Body i's own gravity and inertia (Eqs. 11, 24–25) about its frame's origin, where its
// children's loads are added next: f = m (a − g) + ω̇ × h + ω × (ω × h),
// n = I_O ω̇ + ω × I_O ω + h × (a − g).
void setBodyLoads(const Model::SpatialInertia& body, const Vec3& omega, const Vec3& omegaDot,
                  const Vec3& accel, Vec3& force, Vec3& moment) {
  const Vec3& h = body.firstMoment;
  const Mat3& inertia = body.inertiaAboutOrigin;
  const Vec3 ownForce = body.mass * accel + omegaDot.cross(h) + omega.cross(omega.cross(h));
  const Vec3 ownMoment = inertia * omegaDot + omega.cross(inertia * omega) + h.cross(accel);
  force = ownForce;
  moment = ownMoment;
}

// Gravity in frame M and the arm root's motion (body 0); reusing, whether it moved.
template <bool reuse>
void rootMotion(const Model& model, const State& state, Workspace& ws) {
  // Gravity in frame M (Eqs. 1, 14): g_W = [0, 0, −g] seen in M is −g times W_M R's last row.
  if (state.slope != ws.gravitySlope || state.heading != ws.gravityHeading) {
    ws.gravity = -kGravity * vehicleInWorld(state.slope, state.heading).rotation.row(2).transpose();
    ws.gravitySlope = state.slope;
    ws.gravityHeading = state.heading;
  }
  // The arm root moves with the platform (Eqs. 15–18 at O_R).
  const PlatformMotion& motion = state.platform;
  const Mat3 toRoot = model.armRootRotation().transpose();
  const Vec3 rootAcceleration =
      platformPointAcceleration(platformOriginAcceleration(motion), motion.velocity.z(),
                                motion.acceleration.z(), model.originR());
  const Vec3 omega = toRoot.col(2) * motion.velocity.z();
  const Vec3 omegaDot = toRoot.col(2) * motion.acceleration.z();
  const Vec3 accelMinusG = toRoot * (rootAcceleration - ws.gravity);
  if constexpr (reuse) {
    ws.bodyMoved[0] = !ws.motionKept || omega != ws.omega[0] || omegaDot != ws.omegaDot[0] ||
                      accelMinusG != ws.accelMinusG[0];
  }
  ws.omega[0] = omega;
  ws.omegaDot[0] = omegaDot;
  ws.accelMinusG[0] = accelMinusG;
}

// Every joint's transform whose q changed since it was computed (Eqs. 2–3); a mimic body takes
// its leader's q scaled (URDF <mimic>). Reusing, those bodies are flagged moved.
template <bool reuse>
void jointTransforms(const Model& model, const State& state, Workspace& ws) {
  const Model::AxisAlignedJoint* joints = model.axisAlignedJoints().data();
  const double* q = state.q.data();
  for (int k = 0; k < model.treeJointCount(); ++k) {
    const Model::AxisAlignedJoint& aligned = joints[k];
    const double position = aligned.multiplier * q[aligned.stateJoint] + aligned.qOffset;
    const bool changed = position != ws.transformQ[k];
    if constexpr (reuse) ws.bodyMoved[k + 1] = changed;
    if (!changed) continue;
    jointTransform(aligned, aligned.type, position, ws.jointRotation[k + 1], ws.jointOffset[k + 1]);
    ws.transformQ[k] = position;
  }
}

// computeArmKinematics; with `reuse`, a body whose motion is unchanged since the last such call
// is skipped and flagged so in ws.bodyMoved (armBaseWrench<true> keeps its own loads).
template <bool reuse>
void armKinematics(const Model& model, const State& state, Workspace& ws) {
  rootMotion<reuse>(model, state, ws);
  jointTransforms<reuse>(model, state, ws);
  // The workspace's arrays through local pointers: Eigen's packet stores may alias anything,
  // so a vector's own storage pointer would be reloaded after every store otherwise.
  const Model::AxisAlignedJoint* joints = model.axisAlignedJoints().data();
  const Mat3* rotations = ws.jointRotation.data();
  const Vec3* offsets = ws.jointOffset.data();
  Vec3* omega = ws.omega.data();
  Vec3* omegaDot = ws.omegaDot.data();
  Vec3* accelMinusG = ws.accelMinusG.data();
  char* moved = ws.bodyMoved.data();
  const double* qd = state.qd.data();
  const double* qdd = state.qdd.data();

  // Outward recursion over the tree, parents first, each body in its axis-aligned frame
  // (Eqs. 7–10). Reusing, a body whose parent, joint position, rate and acceleration are what
  // they were keeps its motion (a probe that moves one joint recomputes only its subtree).
  double* lastRate = ws.motionRate.data();
  double* lastRateDot = ws.motionRateDot.data();
  for (const int k : model.treeOrder()) {
    const Model::AxisAlignedJoint& aligned = joints[k];
    const int i = k + 1, p = aligned.parentBody;
    const double rate = aligned.multiplier * qd[aligned.stateJoint];
    const double rateDot = aligned.multiplier * qdd[aligned.stateJoint];
    if constexpr (reuse) {
      moved[i] = moved[i] || moved[p] || rate != lastRate[k] || rateDot != lastRateDot[k];
      if (!moved[i]) continue;
      lastRate[k] = rate;
      lastRateDot[k] = rateDot;
    }
    const Mat3& rotation = rotations[i];
    const Vec3& offset = offsets[i];

    const Vec3 omegaParent = omega[p];
    const Vec3 carriedOmega = rotation.transpose() * omegaParent;
    const Vec3 carriedOmegaDot = rotation.transpose() * omegaDot[p];
    const Vec3 carriedCrossZ(carriedOmega.y(), -carriedOmega.x(), 0.0);  // ω × z
    // Eq. 10; a joint at its parent's origin (offset zero, common) carries the acceleration.
    Vec3 parentOriginAccel = accelMinusG[p];
    if (!offset.isZero(0.0)) {
      parentOriginAccel += omegaDot[p].cross(offset) + omegaParent.cross(omegaParent.cross(offset));
    }
    const Vec3 originAccel = rotation.transpose() * parentOriginAccel;
    if (aligned.type == JointType::Revolute) {
      omega[i] = carriedOmega + Vec3(0.0, 0.0, rate);                                  // Eq. 7
      omegaDot[i] = carriedOmegaDot + rate * carriedCrossZ + Vec3(0.0, 0.0, rateDot);  // Eq. 8
      accelMinusG[i] = originAccel;
    } else {
      omega[i] = carriedOmega;
      omegaDot[i] = carriedOmegaDot;
      accelMinusG[i] = originAccel + 2.0 * rate * carriedCrossZ + Vec3(0.0, 0.0, rateDot);
    }
  }
  ws.motionKept = reuse;  // only a reusing call keeps motionRate and bodyMoved current
}

// computeArmBaseWrench after armKinematics<reuse>: reusing, only moved bodies' own loads.
template <bool reuse>
void armBaseWrench(const Model& model, const State& state, Workspace& ws) {
  assert(ws.joints == model.jointCount() && "computeArmKinematics checks the workspace first");
  const Model::AxisAlignedJoint* joints = model.axisAlignedJoints().data();
  const int tree = model.treeJointCount();
  // Local pointers as in computeArmKinematics.
  const Vec3* omega = ws.omega.data();
  const Vec3* omegaDot = ws.omegaDot.data();
  const Vec3* accelMinusG = ws.accelMinusG.data();
  Vec3* force = ws.jointForce.data();
  Vec3* moment = ws.jointMoment.data();
  double* mass = ws.subtreeMass.data();
  Vec3* massMoment = ws.subtreeMassMoment.data();
  // Each body's own loads (reusing: recomputed only where its motion changed).
  const char* moved = ws.bodyMoved.data();
  Vec3* ownForce = ws.bodyForce.data();
  Vec3* ownMoment = ws.bodyMoment.data();
  for (int i = 0; i <= tree; ++i) {
    const Model::SpatialInertia& body = i == 0 ? model.armRootSpatial() : joints[i - 1].spatial;
    if constexpr (reuse) {
      if (moved[i])
        setBodyLoads(body, omega[i], omegaDot[i], accelMinusG[i], ownForce[i], ownMoment[i]);
      force[i] = ownForce[i];
      moment[i] = ownMoment[i];
    } else {
      setBodyLoads(body, omega[i], omegaDot[i], accelMinusG[i], force[i], moment[i]);
    }
    mass[i] = body.mass;
    massMoment[i] = body.firstMoment;
  }
  addToolLoads(model, state, ws);
  // Inward recursion (Eqs. 27–28), children before parents: each body's wrench and mass moment
  // carried into its parent's frame, f_p += R f_i, n_p += R n_i + p_i × R f_i.
  const Mat3* rotations = ws.jointRotation.data();
  const Vec3* offsets = ws.jointOffset.data();
  const std::vector<int>& order = model.treeOrder();
  for (auto k = order.rbegin(); k != order.rend(); ++k) {
    const int i = *k + 1, p = joints[*k].parentBody;
    const Mat3& rotation = rotations[i];
    const Vec3& offset = offsets[i];
    const Vec3 carriedForce = rotation * force[i];
    const Vec3 carriedMoment = rotation * moment[i];
    const Vec3 carriedMassMoment = rotation * massMoment[i];
    force[p] += carriedForce;
    mass[p] += mass[i];
    if (offset.isZero(0.0)) {  // at its parent's origin
      moment[p] += carriedMoment;
      massMoment[p] += carriedMassMoment;
    } else {
      moment[p] += carriedMoment + offset.cross(carriedForce);
      massMoment[p] += carriedMassMoment + mass[i] * offset;
    }
  }

  Report& r = ws.report;
  // Joint torques: the wrench on body k along its axis, z of the axis-aligned frame (Eq. 28).
  // A mimic joint's load is its leader's too, by virtual work: τ_leader += multiplier · τ_k.
  std::fill(r.jointTorque.begin(), r.jointTorque.end(), 0.0);
  double* torque = r.jointTorque.data();
  for (int k = 0; k < tree; ++k) {
    const Model::AxisAlignedJoint& aligned = joints[k];
    const double alongAxis =
        aligned.type == JointType::Revolute ? moment[k + 1].z() : force[k + 1].z();
    torque[aligned.stateJoint] += aligned.multiplier * alongAxis;
  }
  // Eq. 29: the arm's wrench on the platform is −w, here about O_R in frame R (parallel to M).
  r.baseForce = -(model.armRootRotation() * force[0]);
  r.baseMoment = -(model.armRootRotation() * moment[0]);
}

}  // namespace

const char* toString(TipOverStatus status) {
  switch (status) {
    case TipOverStatus::Safe:
      return "safe";
    case TipOverStatus::Avoiding:
      return "avoiding";
    case TipOverStatus::Stop:
      return "stop";
  }
  return "unknown";
}

const char* toString(StatusReason reason) {
  switch (reason) {
    case StatusReason::MarginAboveTom2:
      return "TOM_max is below TOM_2: stable with margin";
    case StatusReason::InsideTriggerBand:
      return "TOM_max is between TOM_2 and TOM_1: avoidance runs";
    case StatusReason::PastTom1:
      return "TOM_max exceeds TOM_1: stop requested";
    case StatusReason::TractionLacking:
      return "the ground cannot supply the traction needed: stop requested";
  }
  return "unknown";
}

Workspace makeWorkspace(const Model& model) {
  const auto bodies = static_cast<size_t>(model.treeJointCount() + 1);
  const auto axes = static_cast<size_t>(model.axisCount());
  Workspace ws;
  ws.joints = model.jointCount();
  ws.axes = model.axisCount();
  ws.jointRotation.assign(bodies, Mat3::Identity());
  ws.jointOffset.assign(bodies, Vec3::Zero());
  ws.transformQ.assign(bodies - 1, std::numeric_limits<double>::quiet_NaN());
  // Read only after a reusing call set them (motionKept starts false: every body moved).
  ws.motionRate.assign(bodies - 1, 0.0);
  ws.motionRateDot.assign(bodies - 1, 0.0);
  ws.bodyMoved.assign(bodies, 1);
  ws.bodyForce.assign(bodies, Vec3::Zero());
  ws.bodyMoment.assign(bodies, Vec3::Zero());
  ws.omega.assign(bodies, Vec3::Zero());
  ws.omegaDot.assign(bodies, Vec3::Zero());
  ws.accelMinusG.assign(bodies, Vec3::Zero());
  ws.jointForce.assign(bodies, Vec3::Zero());
  ws.jointMoment.assign(bodies, Vec3::Zero());
  ws.subtreeMass.assign(bodies, 0.0);
  ws.subtreeMassMoment.assign(bodies, Vec3::Zero());
  ws.linkPose.assign(bodies, Pose{});
  ws.forceAngleCosine.assign(axes, 0.0);
  Report& r = ws.report;
  for (auto* perAxis : {&r.tom, &r.tomOpt, &r.deltaTom, &r.zmpDistance, &r.forceAngle,
                        &r.momentHeight, &r.supportForces}) {
    perAxis->assign(axes, 0.0);
  }
  r.jointTorque.assign(static_cast<size_t>(model.jointCount()), 0.0);
  return ws;
}

void requireFits(const Model& model, const State& state, const Workspace& ws, const char* caller) {
  const int n = model.jointCount();
  const auto others = static_cast<std::size_t>(model.toolCount() - 1);
  // The usual case, checked before any message is built.
  if (state.q.size() == n && state.qd.size() == n && state.qdd.size() == n &&
      state.otherPayloads.size() == others && state.otherToolWrenches.size() == others &&
      ws.joints == n && ws.axes == model.axisCount()) {
    return;
  }
  for (const auto& [vector, name] :
       {std::pair{&state.q, "q"}, {&state.qd, "qd"}, {&state.qdd, "qdd"}}) {
    if (vector->size() != n) {
      throw std::invalid_argument(std::string(caller) + ": " + name + " has " +
                                  std::to_string(vector->size()) + " values, the model has " +
                                  std::to_string(n) + " joints");
    }
  }
  if (state.otherPayloads.size() != others || state.otherToolWrenches.size() != others) {
    throw std::invalid_argument(std::string(caller) + ": the state has " +
                                std::to_string(state.otherPayloads.size() + 1) +
                                " payloads, the model has " + std::to_string(model.toolCount()) +
                                " tools; make it with makeState");
  }
  if (ws.joints != n || ws.axes != model.axisCount()) {
    throw std::invalid_argument(
        std::string(caller) + ": the workspace was made for " + std::to_string(ws.joints) +
        " joints and " + std::to_string(ws.axes) + " axes, the model has " + std::to_string(n) +
        " and " + std::to_string(model.axisCount()) + "; make it with makeWorkspace");
  }
}

void computeArmKinematics(const Model& model, const State& state, Workspace& ws) {
  requireFits(model, state, ws, "computeArmKinematics");
  armKinematics<false>(model, state, ws);
}

void computeArmBaseWrench(const Model& model, const State& state, Workspace& ws) {
  armBaseWrench<false>(model, state, ws);
}

void computeArmLoadsReusing(const Model& model, const State& state, Workspace& ws) {
  requireFits(model, state, ws, "computeArmLoadsReusing");
  armKinematics<true>(model, state, ws);
  armBaseWrench<true>(model, state, ws);
}

void computeBodyPoses(const Model& model, const State& state, Workspace& ws) {
  requireFits(model, state, ws, "computeBodyPoses");
  // Eq. 6 without the world part: B_0 is the arm root's link frame at O_R. linkPose holds the
  // axis-aligned frames B_k until every child has used its parent's, then the link frames.
  ws.linkPose[0] = {model.armRootRotation(), model.originR()};
  for (const int k : model.treeOrder()) {
    const Model::AxisAlignedJoint& aligned = model.axisAlignedJoints()[k];
    const double q = aligned.multiplier * state.q[aligned.stateJoint] + aligned.qOffset;
    Pose step;
    jointTransform(aligned, aligned.type, q, step.rotation, step.translation);
    ws.linkPose[static_cast<std::size_t>(k + 1)] =
        ws.linkPose[static_cast<std::size_t>(aligned.parentBody)].compose(step);
  }
  const auto toolFrame = static_cast<std::size_t>(model.toolBody() + 1);
  ws.toolPose = ws.linkPose[toolFrame].compose(model.toolInAxisFrame());
  for (int k = 0; k < model.treeJointCount(); ++k) {
    Pose& pose = ws.linkPose[static_cast<std::size_t>(k + 1)];
    pose.rotation = pose.rotation * model.axisAlignedJoints()[k].axisFrameInLink.transpose();
  }
}

void computePlatformLoads(const Model& model, const State& state, Workspace& ws) {
  Report& r = ws.report;
  const PlatformMotion& motion = state.platform;
  const RigidBodyInertia& platform = model.platform();

  // Eq. 33 written out for a rigid platform: gravity and d'Alembert force at its COM, and
  // the d'Alembert moment −(I α + ω × I ω), about O_M.
  const Vec3 comAccel =
      platformPointAcceleration(platformOriginAcceleration(motion), motion.velocity.z(),
                                motion.acceleration.z(), platform.com);
  // With ω = ω_z z and α = α_z z: I α = α_z I_z and ω × I ω = ω_z² z × I_z (I_z: I's z column).
  const double yawRate = motion.velocity.z(), yawAcceleration = motion.acceleration.z();
  const auto inertiaZ = platform.inertiaAboutCom.col(2);
  r.platformForce = platform.mass * (ws.gravity - comAccel);
  r.platformMoment =
      platform.com.cross(r.platformForce) -
      (yawAcceleration * inertiaZ + yawRate * yawRate * Vec3(-inertiaZ.y(), inertiaZ.x(), 0.0));

  // Whole robot with the payload, frame M: the platform and the arm subtree.
  r.mass = platform.mass + ws.subtreeMass[0];
  const Vec3 massMoment = platform.mass * platform.com +
                          model.armRootRotation() * ws.subtreeMassMoment[0] +
                          ws.subtreeMass[0] * model.originR();
  r.com = r.mass > 0.0 ? Vec3(massMoment / r.mass) : Vec3::Zero();

  // Everything but the ground, about O_M.
  r.appliedForce = r.platformForce + r.baseForce;
  r.appliedMoment = r.platformMoment + r.baseMoment + model.originR().cross(r.baseForce);
}

void computeWheelTerrain(const Model& model, const Parameters& parameters, const State& state,
                         Workspace& ws) {
  Report& r = ws.report;
  const Vec3& v = state.platform.velocity;

  // The ground balances the applied loads: normal force −F_z, and in the plane −F_xy plus the
  // rolling resistance μN along the motion that the wheels' traction must overcome (Eqs. 19–21).
  r.normalForce = -r.appliedForce.z();
  const Vec2 travel(v.x(), v.y());
  const double speed = travel.norm();
  const Vec2 resistance =
      speed > 1e-9 ? Vec2(travel * (parameters.terrain.rollingFriction * r.normalForce / speed))
                   : Vec2::Zero();
  r.tractionForce = -r.appliedForce.head<2>() + resistance;
  r.tractionOk = groundLoaded(r) &&
                 r.tractionForce.norm() <= parameters.terrain.tractionCoefficient * r.normalForce;

  // ICR offsets from O_R (Eqs. 16–17), from O_R's velocity in frame M.
  const double wz = v.z();
  r.icrDefined = wz != 0.0;
  if (r.icrDefined) {
    const Vec3 velocityR = Vec3(v.x(), v.y(), 0.0) + Vec3(0.0, 0.0, wz).cross(model.originR());
    r.icrOffsetX = -velocityR.y() / wz;
    r.icrOffsetY = velocityR.x() / wz;
  } else {
    r.icrOffsetX = r.icrOffsetY = 0.0;
  }
}

void computeTipOverMoments(const Model& model, const Parameters& parameters, Workspace& ws) {
  Report& r = ws.report;
  assert(ws.axes == model.axisCount() && "computeArmKinematics checks the workspace first");
  const Vec3& force = r.appliedForce;
  const Vec3& moment = r.appliedMoment;
  const int n = model.axisCount();

  // Eq. 30: TOM_i = o_i · (M − p_i × F); with p_i and o_i in the ground plane the force enters
  // only through F_z. TOM_opt (Eq. 34) carries the same normal load at the polygon centroid.
  r.tomMax = -std::numeric_limits<double>::infinity();
  r.sigma = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& p = model.polygon()[i];
    const Vec2& o = model.axisDirections()[i];
    const double tom =
        o.x() * moment.x() + o.y() * moment.y() - force.z() * (o.x() * p.y() - o.y() * p.x());
    const Vec2 inward(-o.y(), o.x());
    const double tomOpt = force.z() * inward.dot(model.polygonCentroid() - p);
    r.tom[i] = tom;
    r.tomOpt[i] = tomOpt;
    r.deltaTom[i] = tom - tomOpt;
    r.sigma += 0.5 * r.deltaTom[i] * r.deltaTom[i];  // Eq. 35
    if (tom > r.tomMax) {
      r.tomMax = tom;
      r.tomMaxAxis = i;
    }
  }

  // Algorithm 1: traction first, then the margins.
  if (!r.tractionOk) {
    r.status = TipOverStatus::Stop;
    r.reason = StatusReason::TractionLacking;
    return;
  }
  switch (marginBand(r.tomMax, parameters.margins)) {
    case MarginBand::PastTom1:
      r.status = TipOverStatus::Stop;
      r.reason = StatusReason::PastTom1;
      break;
    case MarginBand::TriggerBand:
      r.status = TipOverStatus::Avoiding;
      r.reason = StatusReason::InsideTriggerBand;
      break;
    case MarginBand::Safe:
      r.status = TipOverStatus::Safe;
      r.reason = StatusReason::MarginAboveTom2;
      break;
  }
}

void computeStabilityCriteria(const Model& model, Workspace& ws) {
  Report& r = ws.report;
  const Vec3& force = r.appliedForce;
  const Vec3& moment = r.appliedMoment;
  const int n = model.axisCount();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();

  // ZMP: the ground point about which the applied moment has no in-plane part.
  const bool loaded = groundLoaded(r);
  r.zmp = loaded ? Vec2(-moment.y() / force.z(), moment.x() / force.z()) : Vec2(nan, nan);

  // Force-angle (Papadopoulos–Rey): net force and moment at the COM, per axis.
  const Vec3 momentAtCom = moment - r.com.cross(force);
  const double forceMagnitude = force.norm();

  r.zmpMargin = std::numeric_limits<double>::infinity();
  r.forceAngleMeasure = std::numeric_limits<double>::infinity();
  r.momentHeightMeasure = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Vec2& p2 = model.polygon()[i];
    const Vec2& o2 = model.axisDirections()[i];
    const Vec2 inward(-o2.y(), o2.x());
    r.zmpDistance[i] = loaded ? inward.dot(r.zmp - p2) : nan;
    r.zmpMargin = loaded ? std::min(r.zmpMargin, r.zmpDistance[i]) : nan;

    // Force-angle: the force normal to the axis plus the couple about it as a force pair,
    // f* = (1 − â âᵀ) f_r + l × (â âᵀ n_r) / |l|², against l, the perpendicular from the COM
    // to the axis. Both lie in the plane normal to â, so f* × l is along â and
    // θ = atan2(−(f* × l)·â, f*·l): positive while f* passes inside the axis. With l ⊥ â
    // the |l|² cancels: (f* × l)·â = (f_r × l)·â + n_r·â and f*·l = f_r·l (docs/theory.md).
    // With â = (o_x, o_y, 0) and the inward normal ν = z × â in the ground plane,
    // l = d ν − c_z z, d = ν·(p − c); then (f_r × l)·â = −d f_z − c_z (f_r·ν).
    // The arc tangents come in a loop of their own below, where the latency of one overlaps
    // the next; r.forceAngle holds the sine until then. An axis through the COM has θ = 0.
    const double d = inward.x() * (p2.x() - r.com.x()) + inward.y() * (p2.y() - r.com.y());
    double sine = 0.0, cosine = 1.0;
    if (d * d + r.com.z() * r.com.z() > 1e-24) {
      const double inwardForce = force.x() * inward.x() + force.y() * inward.y();  // f_r·ν
      sine = d * force.z() + r.com.z() * inwardForce -
             (momentAtCom.x() * o2.x() + momentAtCom.y() * o2.y());
      cosine = d * inwardForce - r.com.z() * force.z();
    }
    r.forceAngle[i] = sine;
    ws.forceAngleCosine[i] = cosine;

    // Moment-height (Moosavian–Alipour): the platform's inertia about the axis times the
    // restoring moment about it.
    const double inertiaAboutAxis = model.platformInertiaAboutAxes()[i];
    r.momentHeight[i] = inertiaAboutAxis * -r.tom[i];
    r.momentHeightMeasure = std::min(r.momentHeightMeasure, r.momentHeight[i]);
  }
  for (int i = 0; i < n; ++i) {
    const double sine = r.forceAngle[i], cosine = ws.forceAngleCosine[i];
    // In the right half-plane, the usual case, the inlined atan2 saves a call and a division.
    const double angle = cosine > 0.0 ? arcTangentOf(sine, cosine) : std::atan2(sine, cosine);
    r.forceAngle[i] = angle;
    r.forceAngleMeasure = std::min(r.forceAngleMeasure, angle * forceMagnitude);
  }

  // Normal support forces: least-norm balance of [N, −M_x, −M_y] (a chassis on equal springs).
  const Vec3 balance(r.normalForce, -moment.x(), -moment.y());
  for (int j = 0; j < n; ++j) r.supportForces[j] = model.supportForceMap().row(j).dot(balance);
}

const Report& evaluate(const Model& model, const Parameters& parameters, const State& state,
                       Workspace& ws) {
  computeArmKinematics(model, state, ws);
  computeArmBaseWrench(model, state, ws);
  computePlatformLoads(model, state, ws);
  computeWheelTerrain(model, parameters, state, ws);
  computeTipOverMoments(model, parameters, ws);
  computeStabilityCriteria(model, ws);
  return ws.report;
}

}  // namespace tipover
