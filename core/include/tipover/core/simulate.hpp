// Closed-loop simulation of Section V.A: the arm follows a joint trajectory or a tool path,
// the platform a velocity profile ξ(t), and Algorithm 1's avoidance (avoidance.hpp) adds its
// joint rates or platform velocity changes on top, once per period. Every period is evaluated
// (evaluate.hpp) and recorded. docs/theory.md, "The closed-loop simulation", gives the
// integration scheme and why.
//
// Frames and units as in model.hpp and state.hpp: SI, radians, platform quantities in frame M,
// tool paths in frame R (origin O_R, axes parallel to M).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// One piece of the platform's velocity profile: from `start` until the next piece starts,
// ξ(t) = velocity + acceleration · (t − start).
struct VelocitySegment {
  double start = 0.0;                // s
  Vec3 velocity = Vec3::Zero();      // ξ at `start`: v_x, v_y (m/s), ω_z (rad/s), frame M
  Vec3 acceleration = Vec3::Zero();  // dξ/dt: m/s², m/s², rad/s²
};

// ξ(t), the task's platform velocity: pieces in increasing start time, the first at t = 0.
// No pieces: at rest.
struct PlatformProfile {
  std::vector<VelocitySegment> segments;

  [[nodiscard]] Vec3 velocity(double time) const;
};

// The arm passes q at `time` (s, > 0; the arm starts at the scenario's initial q at t = 0).
struct JointWaypoint {
  double time = 0.0;
  Eigen::VectorXd q;
};

enum class JointInterpolation {
  Linear,  // constant rates between waypoints
  Smooth,  // q_a + (q_b − q_a)(3s² − 2s³): zero rate at every waypoint
};

// A path of the tool link's origin in frame R, per axis k:
// p_k(t) = center_k + amplitude_k · sin(angularFrequency_k · t + phase_k).
struct ToolPath {
  Vec3 center = Vec3::Zero();            // m
  Vec3 amplitude = Vec3::Zero();         // m
  Vec3 angularFrequency = Vec3::Zero();  // rad/s
  Vec3 phase = Vec3::Zero();             // rad
  // Translate the whole path so that it starts where the tool is at t = 0 (no lead-in).
  bool startAtTool = true;

  [[nodiscard]] Vec3 position(double time) const;
};

// Resolved-rate inverse kinematics for a tool path: damped least squares on the tool's
// position, q̇ = q̇_pref + Jᵀ(J Jᵀ + λ² I)⁻¹ (ṗ_d + K e − J q̇_pref), joints that would pass a
// rate or position limit held at it and the rest solved again.
struct InverseKinematicsGains {
  double gain = 20.0;     // K, 1/s: feedback on the position error e
  double damping = 0.01;  // λ, m per rad
};

// The arm's task. A joint task (Hold, JointTrajectory) is tracked period by period: the
// task's rate takes the arm to the trajectory's next point shifted by all the joint motion
// the avoidance has added so far, so the avoidance's adjustment persists and a lag from a
// rate limit is made up. A tool path is followed by InverseKinematicsGains' law, the
// avoidance acting in its null space.
enum class ArmTaskKind {
  Hold,             // hold the initial q (the paper's cases 1, 3, 4)
  JointTrajectory,  // waypoints in joint space
  ToolPath,         // the tool's position follows `toolPath`
};

struct ArmTask {
  ArmTaskKind kind = ArmTaskKind::Hold;
  std::vector<JointWaypoint> waypoints;  // JointTrajectory
  JointInterpolation interpolation = JointInterpolation::Linear;
  ToolPath toolPath;  // ToolPath
  InverseKinematicsGains inverseKinematics;
};

struct Scenario {
  std::string name;
  // q, slope, heading, payload and tool wrench at t = 0. Its rates, accelerations and platform
  // motion are ignored: they follow from the arm task and the platform profile.
  State initial;
  ArmTask arm;
  PlatformProfile platform;
  double duration = 2.0;  // s
  // The run's parameters: the robot's (LoadedRobot::parameters) with what the scenario
  // changes. parameters.period is the step (the paper's 1 ms planning cycle); the scheme,
  // gains, margins, limits, terrain, arm-optimal rate and the avoidance's acceleration limit
  // are Algorithm 1's. A scenario made without a robot's parameters must fill jointGains.
  Parameters parameters;
};

// Checks a scenario against its model: its parameters (validateParameters), sizes, finite
// numbers, joint positions and waypoints within the limits, increasing waypoint and segment
// times, a step no longer than the duration. Throws std::invalid_argument (DescriptionError
// for the parameters) naming the offending value.
void validateScenario(const Model& model, const Scenario& scenario);

// One column per recorded instant t_k = k · Δt (Δt = parameters.period), k = 0 … steps: the state
// at t_k and what was commanded for the period [t_k, t_k+1). Rates and accelerations are those of
// the integrated motion (see docs/theory.md): qd is (q_{k+1} − q_k)/Δt, qdd is (qd_k −
// qd_{k−1})/Δt, platformAcceleration is (ξ_{k+1} − ξ_k)/Δt.
struct SimulationHistory {
  std::vector<double> time;               // s
  Eigen::MatrixXd q, qd, qdd;             // joints × samples
  Eigen::Matrix3Xd platformVelocity;      // ξ: m/s, m/s, rad/s
  Eigen::Matrix3Xd platformAcceleration;  // dξ/dt
  std::vector<double> heading;            // φ_m, rad (integrated from ω_z)
  Eigen::MatrixXd tom, deltaTom;          // axes × samples, N·m
  Eigen::MatrixXd supportForces;          // contacts × samples, N
  Eigen::MatrixXd jointTorque;            // joints × samples: Report::jointTorque, N·m or N
  std::vector<double> tomMax, sigma, sqrtSigma;  // N·m, N²·m², N·m
  std::vector<TipOverStatus> status;
  std::vector<AvoidanceAction> action;  // Continue when the scheme is None
  Eigen::Matrix3Xd toolPosition;        // tool link origin, frame R, m
  Eigen::Matrix3Xd toolTarget;          // the path's point at t_k (ToolPath only), m

  [[nodiscard]] int samples() const { return static_cast<int>(time.size()); }
};

// Over all samples.
struct SimulationSummary {
  double duration = 0.0;        // s
  int steps = 0;                // periods integrated; samples = steps + 1
  double maxAbsDeltaTom = 0.0;  // max over time and axes of |ΔTOM_i|, N·m
  double tomMax = 0.0;          // max over time of TOM_max, N·m
  double rmsSqrtSigma = 0.0;    // sqrt(Σ σ(t_i) / N_t): Table 3's column, N·m
  double meanSqrtSigma = 0.0;   // Σ √σ(t_i) / N_t, N·m
  // At the end of the run (the last sample): max over axes of |ΔTOM_i|, TOM_max and √σ, N·m.
  double finalMaxAbsDeltaTom = 0.0;
  double finalTomMax = 0.0;
  double finalSqrtSigma = 0.0;
  bool stable = true;          // TOM_max < 0 at every sample: no wheel lifts
  bool stopRequested = false;  // Algorithm 1 asked to stop at some sample
  double maxToolError = 0.0;   // ToolPath: max |tool − target|, m; 0 otherwise
};

struct Simulation {
  SimulationHistory history;
  SimulationSummary summary;
};

// Runs the scenario with its parameters: validates it, sizes every buffer once, then
// integrates steps = round(duration / period) periods with no allocation per period.
// Throws std::invalid_argument for an invalid scenario.
[[nodiscard]] Simulation simulate(const Model& model, const Scenario& scenario);

// Hooks for a run on another thread (Tipover Studio's worker): another thread may set
// `cancelRequested` at any time; the simulator polls it and calls `progress` (on its own
// thread, with the periods done and the periods in all) every `progressInterval` periods and
// once at the end. Neither allocates.
struct SimulationControl {
  std::atomic<bool> cancelRequested{false};
  long progressInterval = 100;                          // periods, > 0
  std::function<void(long done, long total)> progress;  // may be empty
  // May be empty; true ends the run at that sample (the history and the summary are those of
  // the samples up to it: the run is causal, so the same as a run of that duration).
  std::function<bool(const SimulationHistory& history, long sample)> stopAt;
};

// As simulate(model, scenario), with `control`'s hooks: nothing when cancelled (what was
// simulated is dropped).
[[nodiscard]] std::optional<Simulation> simulate(const Model& model, const Scenario& scenario,
                                                 SimulationControl& control);

// The state the simulator evaluated at `sample`: the scenario's initial state (slope, payload,
// tool wrench) with the history's q, q̇, q̈, ξ, dξ/dt and heading at that instant.
// The first `samples` samples of `history` (fewer than it has), the rest dropped.
void keepFirstSamples(SimulationHistory& history, int samples);

[[nodiscard]] State recordedState(const Scenario& scenario, const SimulationHistory& history,
                                  int sample);

// The geometric Jacobian of a point p of workspace body `body` (1 … treeJointCount: the body
// of tree joint body − 1) in frame M (3 × state joints), over the tree joints on the path from
// the arm root to that body: joint k adds z_k × (p − o_k) for a revolute joint, z_k for a
// prismatic one (z_k and o_k its axis and origin from computeBodyPoses), times its multiplier,
// to the column of its state joint (a mimic through its leader). The columns of the state
// joints `ikJoints` leaves out (Parameters::ikJoints; empty: none) are zero. `ws` must have
// been filled by computeBodyPoses at the state.
void pointPositionJacobian(const Model& model, const std::vector<bool>& ikJoints,
                           const Workspace& ws, int body, const Vec3& point,
                           Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian);

// pointPositionJacobian of the tool link origin: the joints on the tool's path move it.
void toolPositionJacobian(const Model& model, const std::vector<bool>& ikJoints,
                          const Workspace& ws, Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian);

}  // namespace tipover
