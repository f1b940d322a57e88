// Online tip-over avoidance (Section IV, Algorithm 1, Eqs. 34–36): for one instant, what the
// arm's joint rates and the platform's velocity should change by, over one control period, to
// lower the TOM transfer σ (Eq. 35), or whether to stop. docs/theory.md, "Avoidance
// (Algorithm 1, Eqs. 34–36)", gives every reading of the paper made here.
//
// Frames and units as in model.hpp and state.hpp: SI, radians, platform quantities in frame M.
// Every function takes (model, parameters, state, workspace): the gains, limits, scheme,
// period and arm-optimal rate are the Parameters' (parameters.hpp). They allocate nothing once
// the workspace is made by makeAvoidanceWorkspace(model); suggestAvoidance and
// computeSigmaGradients check the state and the workspace against the model (evaluate.hpp).
#pragma once

#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"

#include <Eigen/Core>

namespace tipover {

// What the suggestion asks for. Only AdjustArm moves the joints and only AdjustPlatform
// changes the platform's velocity (Algorithm 1's either/or); Continue and Stop move nothing.
enum class AvoidanceAction {
  Continue,        // go on with the task unchanged
  AdjustArm,       // add jointRates to the task's joint rates (Algorithm 1, line 11)
  AdjustPlatform,  // add platformVelocityChange to the platform's velocity (line 10)
  Stop,            // stop request (lines 15, 17): traction lacking or TOM_max > TOM_1
};
[[nodiscard]] const char* toString(AvoidanceAction action);

// Why the action is what it is.
enum class AvoidanceReason {
  MarginAboveTom2,      // TOM_max < TOM_2: nothing to do (line 19)
  TractionLacking,      // the ground cannot supply the traction needed (line 17)
  PastTom1,             // TOM_max > TOM_1 (line 15)
  SchemeHoldsArm,       // inside the band, but scheme 1 moves nothing
  ArmNotOptimal,        // inside the band, the arm can still lower σ: adjust it (line 11)
  ArmOptimal,           // inside the band, the arm is optimal: change the platform's velocity (line 10)
  ArmOptimalSchemeHoldsPlatform,  // inside the band, the arm is optimal and scheme 2 may not
                                  // touch the platform: the arm keeps its (small) step
};
[[nodiscard]] const char* toString(AvoidanceReason reason);

// The answer for one state. Joint quantities are in the model's joint order (rad, rad/s for
// revolute joints; m, m/s for prismatic ones); platform quantities are ξ = [v_x, v_y, ω_z] in
// frame M (m/s, m/s, rad/s), as PlatformMotion.
//
// The state passed in carries the actual q and ξ and the task's own motion: qd, qdd and the
// platform's acceleration as the task plans them for this instant. The suggestion says what
// avoidance adds on top for one period. A closed loop therefore keeps the effect of earlier
// suggestions in q and ξ (where advanceState puts it) and passes the task's rates and
// accelerations again each period, not last period's sums.
struct Suggestion {
  TipOverStatus status = TipOverStatus::Safe;          // Algorithm 1's verdict, as Report::status
  StatusReason statusReason = StatusReason::MarginAboveTom2;
  AvoidanceAction action = AvoidanceAction::Continue;
  AvoidanceReason reason = AvoidanceReason::MarginAboveTom2;
  bool armOptimal = false;  // the arm test of Algorithm 1, line 9 (Parameters::armOptimalRate)

  // Δq̇: the joint rates Eq. 36 adds to the task's rates state.qd for the next period, after
  // the limits: |qd + Δq̇| stays within each joint's velocity limit and q + (qd + Δq̇)·Δt
  // within its position limits; where the task's own rate already goes past a limit, Δq̇
  // never adds to it. So a joint at a limit gets no rate further out. Zero unless action is
  // AdjustArm.
  Eigen::VectorXd jointRates;
  // Δξ: the change Eq. 36 adds to the platform's velocity over the period, on top of the
  // task's own ξ + ξ̇·Δt, after the limits ξ_min ≤ ξ + ξ̇·Δt + Δξ ≤ ξ_max (where the task
  // already goes past a limit, Δξ never adds to it).
  // Zero unless action is AdjustPlatform. The platform's acceleration over the period then is
  // state.platform.acceleration + platformAcceleration.
  Vec3 platformVelocityChange = Vec3::Zero();  // m/s, m/s, rad/s
  Vec3 platformAcceleration = Vec3::Zero();    // Δξ / Δt: m/s², m/s², rad/s²

  // At the state.
  double sigma = 0.0;   // σ (Eq. 35), N²·m²
  double tomMax = 0.0;  // N·m
  // ∂σ/∂q at fixed rates, accelerations and platform motion, N²·m² per rad (or per m).
  Eigen::VectorXd sigmaGradientQ;
  // ∂σ/∂ξ_next: σ as a function of the velocity commanded for the next period, the
  // acceleration over the period being (ξ_next − ξ)/Δt on top of the state's; it includes the
  // (1/Δt)·∂σ/∂ξ̇ of the d'Alembert loads. N²·m² per (m/s), per (m/s), per (rad/s).
  Vec3 sigmaGradientXi = Vec3::Zero();
  // −∂σ/∂q · Δq̇: the rate at which the arm's limited step lowers σ (first order), N²·m²/s,
  // computed with the arm step whether or not the action applies it.
  double armDecreaseRate = 0.0;

  // At the state advanced by one period with the suggestion followed (advanceState), fully
  // re-evaluated.
  double expectedSigma = 0.0;
  double expectedTomMax = 0.0;
  TipOverStatus expectedStatus = TipOverStatus::Safe;  // e.g. Stop if the change would ask
                                                       // for more traction than the ground has
};

// Buffers sized once for a model. Read `suggestion`; the rest is scratch.
struct AvoidanceWorkspace {
  Workspace evaluation;   // evaluations of the state and of the probes
  State probe;            // the state with one variable perturbed
  State next;             // the state advanced by one period
  // ∂ΔTOM/∂q (n_axes × n_joints) and ∂ΔTOM/∂ξ_next (n_axes × 3), by central differences.
  Eigen::MatrixXd deltaTomJacobianQ;
  Eigen::Matrix<double, Eigen::Dynamic, 3> deltaTomJacobianXi;
  Eigen::VectorXd deltaTom;      // ΔTOM at the state
  Eigen::VectorXd deltaTomPlus;  // ΔTOM at a probe
  Eigen::VectorXd armStep;       // the arm's limited Δq̇, whether applied or not
  Suggestion suggestion;
};

[[nodiscard]] AvoidanceWorkspace makeAvoidanceWorkspace(const Model& model);

// ΔTOM at the state, its Jacobians and σ's gradients: fills ws.deltaTom,
// ws.deltaTomJacobianQ, ws.deltaTomJacobianXi and, in ws.suggestion, sigma, tomMax, status,
// statusReason, sigmaGradientQ and sigmaGradientXi.
void computeSigmaGradients(const Model& model, const Parameters& parameters, const State& state,
                           AvoidanceWorkspace& ws);

// Algorithm 1 for one state: the status, the action, the limited Eq. 36 step and the σ and
// TOM_max expected one period later. Returns ws.suggestion.
const Suggestion& suggestAvoidance(const Model& model, const Parameters& parameters,
                                   const State& state, AvoidanceWorkspace& ws);

// The state one period later with the suggestion followed and the task's rates and
// accelerations held: q + (qd + Δq̇)·Δt, qd + Δq̇, qdd; ξ + ξ̇·Δt + Δξ, ξ̇ + Δξ/Δt; heading
// + ω_z·Δt; slope, payload and tool wrench unchanged. q and ξ stay within their limits
// (one the task is already past is not made worse); Δt is parameters.period. `next` must be
// sized for the model (makeState).
void advanceState(const Model& model, const Parameters& parameters, const State& state,
                  const Suggestion& suggestion, State& next);

}  // namespace tipover
