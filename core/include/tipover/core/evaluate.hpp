// Evaluating one instant: arm kinematics, the arm's Newton–Euler wrench on the platform,
// the platform's own loads, the tip-over moment about every axis of the support polygon
// (ITOMSC, Eqs. 29–35) and the criteria the paper compares itself with.
//
// Every function takes (model, state, workspace), those that read Algorithm 1's margins or
// the terrain (parameters.hpp) take the Parameters too; they write named workspace fields and
// allocate nothing once the workspace is made by makeWorkspace(model).
//
// Entry points (evaluate, computeArmKinematics, computeBodyPoses) check that the state's q,
// qd and qdd and the workspace fit the model and throw std::invalid_argument saying what
// does not, with the sizes; the steps after them assume it (debug asserts).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// Algorithm 1's verdict.
enum class TipOverStatus { Safe, Avoiding, Stop };
[[nodiscard]] const char* toString(TipOverStatus status);

// Why the status is what it is.
enum class StatusReason {
  MarginAboveTom2,    // TOM_max < TOM_2: far from tipping, nothing to do
  InsideTriggerBand,  // TOM_2 <= TOM_max <= TOM_1: avoidance runs
  PastTom1,           // TOM_max > TOM_1: stop requested
  TractionLacking,    // the ground cannot supply the traction needed (Algorithm 1, step 3)
};
[[nodiscard]] const char* toString(StatusReason reason);

struct Report {
  // Whole robot with the state's payload, frame M.
  double mass = 0.0;        // kg
  Vec3 com = Vec3::Zero();  // m

  // What the arm subtree (arm root link on, payload and tool wrench included) exerts on the
  // platform, about O_R, in frame R (Eq. 29: [F_R, M_R] = -w_1).
  Vec3 baseForce = Vec3::Zero();   // N
  Vec3 baseMoment = Vec3::Zero();  // N·m

  // The platform's own gravity and d'Alembert loads, about O_M, frame M (Eq. 33).
  Vec3 platformForce = Vec3::Zero();
  Vec3 platformMoment = Vec3::Zero();

  // All loads but the ground's: gravity, d'Alembert forces and moments of every body and the
  // tool wrench, about O_M, frame M. The ground reaction balances exactly this.
  Vec3 appliedForce = Vec3::Zero();
  Vec3 appliedMoment = Vec3::Zero();

  // Tip-over moment about axis i, from polygon vertex i to i+1 (Eqs. 30–31), N·m;
  // positive means tipping about that axis, negative is the margin.
  std::vector<double> tom;
  double tomMax = 0.0;
  int tomMaxAxis = 0;
  // TOM_opt,i: the same normal load acting at the polygon centroid (Eq. 34); ΔTOM = TOM − TOM_opt.
  std::vector<double> tomOpt;
  std::vector<double> deltaTom;
  double sigma = 0.0;  // σ = ½ Σ ΔTOM_i² (Eq. 35), N²·m²
  TipOverStatus status = TipOverStatus::Safe;
  StatusReason reason = StatusReason::MarginAboveTom2;

  // Zero moment point on the ground, frame M, and its signed distance to each axis
  // (positive inside the polygon), m.
  Vec2 zmp = Vec2::Zero();
  std::vector<double> zmpDistance;
  double zmpMargin = 0.0;  // smallest zmpDistance

  // Papadopoulos–Rey force-angle: θ_i (rad, negative past axis i) and the measure
  // β = min_i θ_i · |f_r| (N·rad).
  std::vector<double> forceAngle;
  double forceAngleMeasure = 0.0;

  // Moosavian–Alipour moment-height: α_i = I_i · (−TOM_i) with I_i the platform's moment of
  // inertia about axis i (kg·m² · N·m); the measure is the smallest.
  std::vector<double> momentHeight;
  double momentHeightMeasure = 0.0;

  // Normal force at each contact (N): the least-norm distribution that balances the applied
  // loads, i.e. a rigid chassis on equal springs. Negative means that contact would lift.
  std::vector<double> supportForces;

  // The drive torque (revolute, N·m) or force (prismatic, N) of each arm joint, in state
  // order: the component along the joint axis of the moment (force) the parent body exerts on
  // body i (Eq. 28's n_i · z_i, or f_i · z_i), gravity and inertia included; a state joint
  // that mimic joints follow carries their loads too (τ += multiplier · τ_mimic).
  std::vector<double> jointTorque;

  // Wheel–terrain interaction (Eqs. 15–23, Algorithm 1 step 3).
  Vec2 tractionForce = Vec2::Zero();  // in-plane force the wheels must transmit, frame M, N
  double normalForce = 0.0;           // total normal force the ground supplies, N
  bool tractionOk = true;
  bool icrDefined = false;  // false when ω_z = 0
  double icrOffsetX = 0.0;  // d_0: ICR x offset from O_R, frame M (Eq. 16), m
  double icrOffsetY = 0.0;  // b_0: ICR y offset from O_R (Eq. 17), m
};

// Buffers of one evaluation, sized once for a model. Body 0 is the arm root link, body k + 1
// moves with tree joint k (state joints, then mimics, model.hpp). The recursions work in each
// body's axis-aligned frame B_i
// (Model::axisAlignedJoints; B_0 is the arm root's link frame).
struct Workspace {
  // What makeWorkspace sized the buffers for.
  int joints = -1;
  int axes = -1;

  // Filled by computeArmKinematics (Eqs. 7–10), in frame B_i.
  std::vector<Mat3> jointRotation;  // B_i's axes in its parent's B
  std::vector<Vec3> jointOffset;    // B_i's origin in its parent's B, m
  std::vector<Vec3> omega;          // angular velocity, rad/s
  std::vector<Vec3> omegaDot;       // angular acceleration, rad/s²
  std::vector<Vec3> accelMinusG;    // origin's inertial acceleration minus gravity, m/s²
  Vec3 gravity = Vec3::Zero();      // g in frame M (Eq. 14), m/s²
  // What the transforms and gravity above were computed at (NaN: not yet), so that a probe
  // that changes one joint or only the motion recomputes only what it changed.
  std::vector<double> transformQ;                 // per axis-aligned joint, its q
  std::vector<double> motionRate, motionRateDot;  // and its q̇, q̈
  // computeArmLoadsReusing's record: per body, whether its motion changed at the last call (its
  // own loads are then recomputed, else kept); motionKept is false after any other kinematics.
  std::vector<char> bodyMoved;
  bool motionKept = false;
  double gravitySlope = std::numeric_limits<double>::quiet_NaN();
  double gravityHeading = std::numeric_limits<double>::quiet_NaN();

  // Filled by computeArmBaseWrench (Eqs. 24–28), in frame B_i.
  std::vector<Vec3> bodyForce;          // body i's own inertial and gravity force (Eq. 11), N
  std::vector<Vec3> bodyMoment;         // and moment about B_i's origin (Eqs. 24–25), N·m
  std::vector<Vec3> jointForce;         // force the parent exerts on body i (gravity folded in), N
  std::vector<Vec3> jointMoment;        // its moment about B_i's origin, N·m
  std::vector<double> subtreeMass;      // mass of body i's subtree (with the payload), kg
  std::vector<Vec3> subtreeMassMoment;  // Σ m c of those bodies about B_i's origin, kg·m

  // Filled by computeBodyPoses only (drawing, tests): link frames in frame M.
  std::vector<Pose> linkPose;  // body i's link frame (the URDF child link of tree joint i − 1)
  Pose toolPose;               // the tool link frame

  // computeStabilityCriteria's f*·l per axis (the force-angle's cosine), between its loops.
  std::vector<double> forceAngleCosine;

  Report report;
};

[[nodiscard]] Workspace makeWorkspace(const Model& model);

// Throws std::invalid_argument naming `caller` when q, qd or qdd does not have one value per
// joint of `model`, or `ws` was made for another number of joints or axes.
void requireFits(const Model& model, const State& state, const Workspace& ws, const char* caller);

// Velocities and accelerations of the platform and every arm body (Eqs. 1, 7–10, 14–18).
void computeArmKinematics(const Model& model, const State& state, Workspace& ws);
// Link poses in frame M at the state's q (Eqs. 2–6); not needed by evaluate().
void computeBodyPoses(const Model& model, const State& state, Workspace& ws);
// Recursive Newton–Euler from the payload to the arm root: the wrench the arm exerts on the
// platform (Eqs. 24–29). Needs computeArmKinematics.
void computeArmBaseWrench(const Model& model, const State& state, Workspace& ws);
// computeArmKinematics and computeArmBaseWrench, recomputing only the bodies whose motion
// changed since the last call of this function with `ws` (a probe that moves one joint, or only
// the joint rates): the same numbers, bit for bit.
void computeArmLoadsReusing(const Model& model, const State& state, Workspace& ws);
// The platform's gravity and d'Alembert loads, and the whole robot's mass and COM (Eq. 33).
void computePlatformLoads(const Model& model, const State& state, Workspace& ws);
// TOM about every axis, TOM_max, ΔTOM, σ and Algorithm 1's status (Eqs. 30–35). Needs the
// three functions above and computeWheelTerrain.
void computeTipOverMoments(const Model& model, const Parameters& parameters, Workspace& ws);
// Traction needed against what the ground supplies, and the ICR offsets (Eqs. 15–23).
void computeWheelTerrain(const Model& model, const Parameters& parameters, const State& state,
                         Workspace& ws);
// ZMP, force-angle, moment-height and support forces from the same applied loads.
void computeStabilityCriteria(const Model& model, Workspace& ws);

// All of the above in order; returns ws.report.
const Report& evaluate(const Model& model, const Parameters& parameters, const State& state,
                       Workspace& ws);

}  // namespace tipover
