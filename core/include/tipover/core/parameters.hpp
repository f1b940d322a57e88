// The tuning of one run, kept beside the immutable Model: Algorithm 1's margins, the
// avoidance law's gains and limits (Eq. 36), the terrain, the scheme and the control period.
// The profile fills a Parameters (loader), a scenario or the GUI overrides a copy of it; the
// model is never copied to change one of these. Units: SI, radians.
#pragma once

#include <limits>
#include <vector>

#include "tipover/core/model.hpp"

namespace tipover {

// Algorithm 1's margins (N·m): avoidance runs while TOM_2 <= TOM_max <= TOM_1, a stop is
// requested past TOM_1.
struct TipOverMargins {
  double tom1 = -10.0;
  double tom2 = -600.0;
};

// Wheel–terrain contact (Eqs. 19–21).
struct TerrainParameters {
  double rollingFriction = 0.02;     // μ: rolling resistance per unit normal load
  double tractionCoefficient = 0.6;  // peak tangential/normal force ratio the ground supplies
};

// The paper's schemes (Section V.A): 1 the arm is held, 2 the arm is adjusted by Eq. 36,
// 3 the arm and the platform's velocity together every period (case 4 as the paper ran it;
// Parameters::sequential gives Algorithm 1's strictly sequential reading).
enum class AvoidanceScheme { None = 1, ArmAdjustment = 2, ArmAndPlatform = 3 };
[[nodiscard]] const char* toString(AvoidanceScheme scheme);

// Which components of ξ = [v_x, v_y, ω_z] the avoidance's platform step may change: the case
// or the drive decides. The model has no drive type yet; the profile's "platform_step" key
// (or a scenario) sets it. Case 4 of the paper changes v_x only.
enum class PlatformStepAxes {
  Forward,        // v_x only (the paper's case 4)
  ForwardAndYaw,  // v_x and ω_z (a differential drive)
  All,            // v_x, v_y and ω_z (a holonomic base)
};
[[nodiscard]] const char* toString(PlatformStepAxes axes);
// 1 for each component of ξ the step may change, 0 for the others.
[[nodiscard]] Vec3 platformStepMask(PlatformStepAxes axes);

inline constexpr double kDefaultJointGain = 1e-4;  // k_i when the profile gives none

struct Parameters {
  TipOverMargins margins;
  std::vector<double> jointGains;                     // k_i, one per arm joint (Eq. 36)
  Vec3 platformGains = Vec3(0.2, 0.2, 0.6);           // k_m = [k_x, k_y, k_z] (Eq. 36)
  Vec3 platformVelocityMin = Vec3(-0.4, -0.4, -0.8);  // ξ_min: [v_x, v_y, ω_z], m/s and rad/s
  Vec3 platformVelocityMax = Vec3(0.4, 0.4, 0.8);     // ξ_max
  // The state joints the IK (tool targets, a tool path, a 3D drag) may move, one flag per
  // state joint (the profile's ik_joints); empty: every state joint. A joint left out keeps
  // its position: its column of the IK's Jacobian is zero.
  std::vector<bool> ikJoints;
  // The platform's acceleration the avoidance may command, |ξ̇| per component (m/s², m/s²,
  // rad/s²): 1 m/s² is a tenth of g and a sixth of what a traction coefficient of 0.6 allows;
  // not from the paper, which gives none (docs/theory.md, "The verified plan").
  Vec3 platformAccelerationLimit = Vec3(1.0, 1.0, 2.0);
  // How fast that acceleration may change, |ξ⃛| per component (m/s³, m/s³, rad/s³), in the
  // recovery at stop: 5 m/s³ takes 1 m/s² to zero in 0.2 s; not from the paper either.
  Vec3 platformJerkLimit = Vec3(5.0, 5.0, 10.0);
  PlatformStepAxes platformStepAxes = PlatformStepAxes::ForwardAndYaw;
  // Scheme 3: false (default) steps the arm and the platform together every period, as the
  // paper's case 4 ran; true applies Algorithm 1 literally: the platform only once the arm is
  // optimal (line 9), the arm otherwise.
  bool sequential = false;
  // How far the suggestion's check looks ahead, s: 0 checks the one period; H > 0 also holds
  // the plan's command for H and compares it with holding the current command.
  double horizon = 0.0;
  TerrainParameters terrain;
  AvoidanceScheme scheme = AvoidanceScheme::ArmAndPlatform;
  double period = 1e-3;  // Δt, s: one control period, the simulator's step (the paper's 1 ms)
  // The arm counts as being in its optimal configuration (Algorithm 1, line 9) when its
  // limited step would lower σ at a rate below armOptimalRate · σ, i.e. by less than this
  // fraction of σ per second (1/s). See docs/theory.md.
  double armOptimalRate = 0.05;
  // An option, off (infinite) by default: how fast the joint rates the avoidance adds may
  // change in a simulation (rad/s², m/s² for a prismatic joint), ramping towards each
  // suggestion. The suggestion's own check (suggestAvoidance) already keeps each step from
  // raising TOM_max; the paper has no ramp.
  double avoidanceAccelerationLimit = std::numeric_limits<double>::infinity();
};

// Whether the IK may move state joint `joint` under `ikJoints` (Parameters::ikJoints).
[[nodiscard]] inline bool ikMayMove(const std::vector<bool>& ikJoints, int joint) {
  return ikJoints.empty() || ikJoints[static_cast<std::size_t>(joint)];
}

// The state joints the avoidance (Eq. 36) moves: those with a gain k_i > 0, in state order.
[[nodiscard]] std::vector<int> avoidanceJoints(const Parameters& parameters);

// The defaults for `model`: every field as above, k_i = kDefaultJointGain for each joint.
[[nodiscard]] Parameters defaultParameters(const Model& model);

// Checks `parameters` against `model`: one finite, non-negative gain per joint, finite
// non-negative platform gains, ξ_min <= ξ_max, finite TOM_2 < TOM_1, μ >= 0, a positive
// traction coefficient, a positive finite period, a non-negative arm-optimal rate, a
// positive acceleration limit, positive platform acceleration limits, a finite horizon >= 0
// and no IK flags or one per joint.
// Throws DescriptionError naming the key as the profile and scenario files spell it
// (joint_gains[2], margins, period, ...).
void validateParameters(const Model& model, const Parameters& parameters);

}  // namespace tipover
