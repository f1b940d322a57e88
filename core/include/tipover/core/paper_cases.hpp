// The simulations of Section V.A as scenarios, and the paper's Table 3. All the presets are
// here; docs/theory.md, "The paper's simulations (Section V.A, Table 3)", says how each was
// read from the paper.
#pragma once

#include <array>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {

// Case 1's accelerations: v_x = 0.04 λ t for these λ (Fig. 5(a)).
inline constexpr std::array<double, 5> kPaperCase1Lambdas = {0.0, 0.05, 0.1, 0.15, 0.2};
inline constexpr double kPaperCase1DefaultLambda = 0.2;

// Case `caseNumber` (1 … 4) of Section V.A under `scheme`, for a six-joint arm (the paper's
// q0 = [π/12, π/2, −2π/3, 0, π/6, 0]): t ∈ [0, 2] s at the 1 ms planning cycle, flat ground,
// a 1 kg payload at the model's default payload point; the scenario's parameters are
// `parameters` with k_i = 1e-4, k_m = [0.2, 0.2, 0.6], μ = 0.02, TOM_1 = −10 N·m,
// TOM_2 = −600 N·m, the scheme, a 1 ms period, the platform step on v_x only (case 4) and
// the avoidance's joint rates ramping at 2 rad/s² (not in the paper, see docs/theory.md);
// the limits and the rest are `parameters'`.
//   1: v_x = 0.04 λ t, the arm holds q0;
//   2: v_x = 0.1 m/s on a 5° slope (facing uphill), the tool follows the circle of radius
//      5 cm at ω = π/2 rad/s, translated to start where the tool is at q0;
//   3, 4: v_x = 0.1 m/s, the arm holds q0 (the paper runs case 3 under schemes 1 and 2 and
//      case 4 under scheme 3; the two cases are the same task).
// `lambda` is used by case 1 only. Throws std::invalid_argument for another case number or
// an arm that does not have six joints.
[[nodiscard]] Scenario paperCase(const Model& model, const Parameters& parameters, int caseNumber,
                                 AvoidanceScheme scheme, double lambda = kPaperCase1DefaultLambda);

// The task profile of a platform moving at `motion`: its velocity with its acceleration
// honoured, each component whose acceleration opposes its velocity (braking) held at zero
// from its standstill on: it never reverses through zero speed.
[[nodiscard]] PlatformProfile clampedAtStandstill(const PlatformMotion& motion, double duration);

// Not the paper's: the avoidance run from one state (Tipover Studio's "auto-avoid"). The arm
// holds the state's q; the platform keeps the state's velocity and acceleration, clamped at
// standstill (clampedAtStandstill); on the state's slope and heading with its payload and tool
// wrench, under `parameters` (the scheme, the time step — their period —, the margins, gains,
// limits and the arm-optimal rate) with the platform step on v_x only, so the avoidance never
// turns the platform (its heading moves only with the state's own ω_z). The state's joint
// rates and accelerations are not part of the task.
[[nodiscard]] Scenario avoidanceScenario(const Model& model, const Parameters& parameters,
                                         const State& from, double duration);

// One row of Table 3 as printed.
struct PaperTable3Row {
  int caseNumber = 0;
  AvoidanceScheme scheme = AvoidanceScheme::None;
  double maxAbsDeltaTom = 0.0;  // |ΔTOM|_max, N·m
  double tomMax = 0.0;          // TOM_max, N·m
  double rmsSqrtSigma = 0.0;    // sqrt(Σ σ(t_i) / N_t), N·m
  bool stable = true;
};

[[nodiscard]] const std::array<PaperTable3Row, 3>& paperTable3();

}  // namespace tipover
