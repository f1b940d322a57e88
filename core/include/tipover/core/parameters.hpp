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
// 3 the arm and then the platform's velocity, as Algorithm 1 orders them.
enum class AvoidanceScheme { None = 1, ArmAdjustment = 2, ArmAndPlatform = 3 };
[[nodiscard]] const char* toString(AvoidanceScheme scheme);

inline constexpr double kDefaultJointGain = 1e-4;  // k_i when the profile gives none

struct Parameters {
  TipOverMargins margins;
  std::vector<double> jointGains;                     // k_i, one per arm joint (Eq. 36)
  Vec3 platformGains = Vec3(0.2, 0.2, 0.6);           // k_m = [k_x, k_y, k_z] (Eq. 36)
  Vec3 platformVelocityMin = Vec3(-0.4, -0.4, -0.8);  // ξ_min: [v_x, v_y, ω_z], m/s and rad/s
  Vec3 platformVelocityMax = Vec3(0.4, 0.4, 0.8);     // ξ_max
  TerrainParameters terrain;
  AvoidanceScheme scheme = AvoidanceScheme::ArmAndPlatform;
  double period = 1e-3;  // Δt, s: one control period, the simulator's step (the paper's 1 ms)
  // The arm counts as being in its optimal configuration (Algorithm 1, line 9) when its
  // limited step would lower σ at a rate below armOptimalRate · σ, i.e. by less than this
  // fraction of σ per second (1/s). See docs/theory.md.
  double armOptimalRate = 0.05;
  // How fast the joint rates the avoidance adds may change in a simulation (rad/s², m/s² for
  // a prismatic joint): they ramp towards each suggestion instead of stepping to it.
  // Infinite: they step, as Eq. 36 literally has it (docs/theory.md says why that fails at
  // 1 kHz).
  double avoidanceAccelerationLimit = std::numeric_limits<double>::infinity();
};

// The defaults for `model`: every field as above, k_i = kDefaultJointGain for each joint.
[[nodiscard]] Parameters defaultParameters(const Model& model);

// Checks `parameters` against `model`: one finite, non-negative gain per joint, finite
// non-negative platform gains, ξ_min <= ξ_max, finite TOM_2 < TOM_1, μ >= 0, a positive
// traction coefficient, a positive finite period, a non-negative arm-optimal rate and a
// positive acceleration limit. Throws DescriptionError naming the key as the profile and
// scenario files spell it (joint_gains[2], margins, period, ...).
void validateParameters(const Model& model, const Parameters& parameters);

}  // namespace tipover
