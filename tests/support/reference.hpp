// An independent reference for the physics tests: forward kinematics, mass properties,
// gravity, polygon geometry and loads computed straight from their definitions. It shares
// no code with core/src (only the plain data types of model.hpp and state.hpp), so a test
// that compares the two compares two implementations.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products for the tests
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/state.hpp"

namespace tipover::test {

inline constexpr double kGravity = 9.81;  // m/s²

// g in frame M on a ground pitched by `slope` with the vehicle yawed by `heading`
// (Eqs. 1 and 14): 9.81·(−sinθ cosφ, sinθ sinφ, −cosθ).
[[nodiscard]] Vec3 gravityInM(double slope, double heading);

// The motion joint `joint` adds at position q: a rotation by q about its axis (Rodrigues)
// or a translation by q along it.
[[nodiscard]] Pose jointMotion(const ArmJoint& joint, double q);

// Frames in frame M at configuration q: body 0 is the arm root link (axes armRootRotation,
// origin O_R), body k + 1 moves with tree joint k (state joints, then mimics); tool is the
// first tool's link frame, tools every tool's (the first, then ModelDescription::otherTools).
struct ArmPoses {
  std::vector<Pose> body;
  Pose tool;
  std::vector<Pose> tools;
};
[[nodiscard]] ArmPoses armPoses(const Model& model, const Eigen::VectorXd& q);

// One rigid body's mass properties in frame M.
struct BodyInM {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // about the COM, M axes
  bool inArmSubtree = false;
};
// Platform, arm root, arm bodies 1..n, then a payload point mass per tool, in that order.
[[nodiscard]] std::vector<BodyInM> bodiesInM(const Model& model, const Eigen::VectorXd& q,
                                             const std::vector<Payload>& payloads);
// With the state's q and payloads; with one payload, at the first tool (the others bare).
[[nodiscard]] std::vector<BodyInM> bodiesInM(const Model& model, const State& state);
[[nodiscard]] std::vector<BodyInM> bodiesInM(const Model& model, const Eigen::VectorXd& q,
                                             const Payload& payload);
// V(q) = −Σ m g·c over every body and the payload (virtual work: τ_i = ∂V/∂q_i at rest).
[[nodiscard]] double potentialEnergy(const Model& model, const Eigen::VectorXd& q,
                                     const Payload& payload, const Vec3& gravity);
// The same with a payload per tool (the first tool's first).
[[nodiscard]] double potentialEnergy(const Model& model, const Eigen::VectorXd& q,
                                     const std::vector<Payload>& payloads, const Vec3& gravity);
[[nodiscard]] double totalMass(const std::vector<BodyInM>& bodies);
[[nodiscard]] Vec3 centerOfMass(const std::vector<BodyInM>& bodies);

// Support polygon geometry in frame M (vertices counterclockwise, on z = 0).
[[nodiscard]] Vec3 axisDirection(const std::vector<Vec2>& polygon, int axis);
[[nodiscard]] Vec3 axisStart(const std::vector<Vec2>& polygon, int axis);
// Signed distance from `point` to the line of axis `axis`, positive inside.
[[nodiscard]] double signedDistanceToAxis(const std::vector<Vec2>& polygon, int axis,
                                          const Vec2& point);
[[nodiscard]] Vec2 areaCentroid(const std::vector<Vec2>& polygon);

// A force and its moment about a stated point, frame M.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};
// The same wrench about another point.
[[nodiscard]] Wrench shiftedTo(const Wrench& wrench, const Vec3& from, const Vec3& to);

// The tool wrench ([f; n] in the tool frame about its origin) in frame M about `point`.
[[nodiscard]] Wrench toolWrenchAbout(const Pose& toolPose, const Vec6& toolWrench,
                                     const Vec3& point);

// Inertial motion of one body at the instant, components in frame M.
struct BodyMotion {
  Vec3 comAcceleration = Vec3::Zero();
  Vec3 omega = Vec3::Zero();
  Vec3 omegaDot = Vec3::Zero();
};
// Motion of every body of bodiesInM (same order) by finite differences along the trajectory
// q(t) = q + q̇t + ½q̈t² with the platform integrated in the ground plane from ξ and ξ̇;
// 5-point central stencils with step `step` (s).
[[nodiscard]] std::vector<BodyMotion> motionsByFiniteDifferences(const Model& model,
                                                                 const State& state, double step);

// The rate of change of the arm subtree's momentum (force) and of its angular momentum about
// the inertial point at `point` (moment), components in frame M: L̇ and Ḣ by 5-point first
// differences of L(t) = Σ m ċ and H(t) = Σ (c − point) × m ċ + I ω, themselves from 5-point
// first differences of the trajectory.
[[nodiscard]] Wrench armMomentumRateAbout(const Model& model, const State& state, const Vec3& point,
                                          double step);

// Gravity and d'Alembert loads of one body about `point`:
// force m(g − a), moment (c − point) × m(g − a) − (I α + ω × I ω).
[[nodiscard]] Wrench bodyLoadsAbout(const BodyInM& body, const BodyMotion& motion,
                                    const Vec3& gravity, const Vec3& point);

// The sum of bodyLoadsAbout over the selected bodies (all, or the arm subtree only), plus
// the tool wrench, about `point`.
enum class BodySelection { All, ArmSubtree, PlatformOnly };
[[nodiscard]] Wrench appliedLoadsAbout(const Model& model, const State& state,
                                       const std::vector<BodyMotion>& motions,
                                       BodySelection selection, const Vec3& point);

// TOM about every axis from the applied loads about O_M: o_i · (moment about vertex i).
[[nodiscard]] std::vector<double> tipOverMoments(const std::vector<Vec2>& polygon,
                                                 const Wrench& aboutOriginM);

// A scale for tolerances: Σ m_k (|g| + |a_k|) (1 m + |c_k|) + |tool wrench| (1 m + |p_tool|),
// the size of the moments that enter the sums.
[[nodiscard]] double loadScale(const Model& model, const State& state,
                               const std::vector<BodyMotion>& motions);

}  // namespace tipover::test
