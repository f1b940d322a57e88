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

#include <Eigen/Core>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// What the suggestion asks for. AdjustArm moves the joints, AdjustPlatform changes the
// platform's velocity, AdjustArmAndPlatform both (scheme 3 by default); Continue and Stop
// move nothing.
enum class AvoidanceAction {
  Continue,              // go on with the task unchanged
  AdjustArm,             // add jointRates to the joint rates (Algorithm 1, line 11)
  AdjustPlatform,        // add platformVelocityChange to the platform's velocity (line 10)
  Stop,                  // stop request (lines 15, 17): traction lacking or TOM_max > TOM_1
  AdjustArmAndPlatform,  // both, every period (the paper's case 4, scheme 3)
};
[[nodiscard]] const char* toString(AvoidanceAction action);

// Why the action is what it is.
enum class AvoidanceReason {
  MarginAboveTom2,  // TOM_max < TOM_2: nothing to do (line 19)
  TractionLacking,  // the ground cannot supply the traction needed (line 17)
  PastTom1,         // TOM_max > TOM_1 (line 15)
  SchemeHoldsArm,   // inside the band, but scheme 1 moves nothing
  ArmNotOptimal,    // inside the band, the arm can still lower σ: adjust it (line 11)
  ArmOptimal,       // inside the band, the arm is optimal: change the platform's velocity (line 10)
  ArmOptimalSchemeHoldsPlatform,  // inside the band, the arm is optimal and scheme 2 may not
                                  // touch the platform: the arm keeps its (small) step
  ArmAndPlatform,  // inside the band, scheme 3: the arm and the platform step together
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
  TipOverStatus status = TipOverStatus::Safe;  // Algorithm 1's verdict, as Report::status
  StatusReason statusReason = StatusReason::MarginAboveTom2;
  AvoidanceAction action = AvoidanceAction::Continue;
  AvoidanceReason reason = AvoidanceReason::MarginAboveTom2;
  bool armOptimal = false;  // the arm test of Algorithm 1, line 9 (Parameters::armOptimalRate)

  // Δq̇: what the joint rates change by for the next period, from the state's rates state.qd
  // (the command held now) to the Eq. 36 command (state.qd − held) − k ∂σ/∂q, where `held`
  // is the avoidance rate already in state.qd (zero unless the caller passes it), after the
  // limits (|qd + Δq̇| within each joint's velocity limit, q + (qd + Δq̇)·Δt within its
  // position limits; where the state's own rate already goes past a limit, Δq̇ never adds to
  // it) and scaled by stepScale. Zero unless the action moves the arm.
  Eigen::VectorXd jointRates;
  // Δξ: the change Eq. 36 adds to the platform's velocity over the period, on top of the
  // task's own ξ + ξ̇·Δt, after the limits ξ_min ≤ ξ + ξ̇·Δt + Δξ ≤ ξ_max (where the task
  // already goes past a limit, Δξ never adds to it).
  // Only the components Parameters::platformStepAxes allows, with the acceleration over the
  // period within Parameters::platformAccelerationLimit (one the task already passes is not
  // made worse), scaled by stepScale. Zero unless the action moves the platform. The
  // platform's acceleration over the period then is state.platform.acceleration +
  // platformAcceleration.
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

  // The verified plan (docs/theory.md, "The verified plan"): the fraction of the limited
  // Eq. 36 step kept, 1 the whole step, 0 none (doing nothing). It is the first of the whole
  // step, the reshaped step and its halvings (from AvoidanceWorkspace::searchStart down; from
  // the whole step for a one-off suggestion) for which, against holding the current command
  // (the same period with jointRates and platformVelocityChange zero), TOM_max one period on
  // is not higher, σ one period on is not above the larger of σ now and σ without, and,
  // for a horizon H > 0, the highest TOM_max along H is not higher.
  double stepScale = 0.0;
  // The step kept is the reshaped one (docs/theory.md, "The verified plan"), not the whole.
  bool reshaped = false;

  // At the state advanced by one period with the suggestion followed (advanceState, in
  // AvoidanceWorkspace::next), fully re-evaluated.
  double expectedSigma = 0.0;
  double expectedTomMax = 0.0;
  TipOverStatus expectedStatus = TipOverStatus::Safe;  // e.g. Stop if the change would ask
                                                       // for more traction than the ground has
  // The same period holding the current command (AvoidanceWorkspace::without).
  double withoutSigma = 0.0;
  double withoutTomMax = 0.0;
  // Along the horizon (Parameters::horizon > 0; otherwise the one period's values): the
  // highest TOM_max and the σ at its end, with the plan and without it (planStateAt).
  double horizonTomMax = 0.0;
  double horizonSigma = 0.0;
  double horizonTomMaxWithout = 0.0;
  double horizonSigmaWithout = 0.0;
};

// The rungs of the verified plan's line search, from the top (docs/theory.md, "The verified
// plan"): the Eq. 36 step whole (this value), then the reshaped step scaled by 1, 1/2, 1/4, ...
inline constexpr double kWholeStepFirst = 2.0;

// Buffers sized once for a model. Read `suggestion`; the rest is scratch but `searchStart`.
struct AvoidanceWorkspace {
  // The rung verifyPlan's line search starts from: kWholeStepFirst (a one-off suggestion: the
  // search from the top), or a scale s <= 1, the reshaped step scaled by s, s/2, ... A closed
  // loop sets it each period to nextSearchStart of the last suggestion (a warm start).
  double searchStart = kWholeStepFirst;
  Workspace evaluation;         // evaluations of the state and of the probes
  State probe;                  // the state with one variable perturbed
  State next;                   // the state advanced by one period with the suggestion
  State without;                // the same period holding the current command
  State along;                  // a state along the horizon
  Eigen::VectorXd held;         // the avoidance rate already in state.qd (see suggestAvoidance)
  Eigen::VectorXd fullArmStep;  // the limited step before stepScale
  Eigen::VectorXd tomWithout;   // TOM per axis one period on, without the step
  // The step's components (joint rates, then ξ) and, for reshaping it, the Eq. 36 step, a
  // probe, the highest axis' rise and σ's gradient per unit of each component.
  Eigen::VectorXd step;
  Eigen::MatrixXd reshape;
  // ∂ΔTOM/∂q (n_axes × n_joints) and ∂ΔTOM/∂ξ_next (n_axes × 3), by central differences.
  Eigen::MatrixXd deltaTomJacobianQ;
  Eigen::Matrix<double, Eigen::Dynamic, 3> deltaTomJacobianXi;
  Eigen::VectorXd deltaTom;      // ΔTOM at the state
  Eigen::VectorXd deltaTomPlus;  // ΔTOM at a probe
  Eigen::VectorXd armStep;       // the arm's limited Eq. 36 Δq̇, before the check
  Eigen::VectorXd zeroRates;     // zero, one per joint
  Suggestion suggestion;
};

[[nodiscard]] AvoidanceWorkspace makeAvoidanceWorkspace(const Model& model);

// The loads and the tip-over moments only, for the probes of the avoidance and the simulator:
// evaluate() without the traction check and the other criteria. TOM, TOM_max, ΔTOM and σ of
// ws.report are those of `state`; its status, traction, support forces and criteria are left
// from the last full evaluation. Returns ws.report.
const Report& evaluateTipOverMoments(const Model& model, const Parameters& parameters,
                                     const State& state, Workspace& ws);
// The rest of evaluate() after evaluateTipOverMoments of the same `state` in `ws` (nothing
// evaluated in between): ws.report becomes exactly evaluate()'s. Returns ws.report.
const Report& completeEvaluation(const Model& model, const Parameters& parameters,
                                 const State& state, Workspace& ws);

// ΔTOM at the state, its Jacobians and σ's gradients: fills ws.deltaTom,
// ws.deltaTomJacobianQ, ws.deltaTomJacobianXi and, in ws.suggestion, sigma, tomMax, status,
// statusReason, sigmaGradientQ and sigmaGradientXi.
// Without `platform`, ws.deltaTomJacobianXi and sigmaGradientXi are left as they were.
void computeSigmaGradients(const Model& model, const Parameters& parameters, const State& state,
                           AvoidanceWorkspace& ws, bool platform = true);

// How much of a suggestion to compute. VerifiedPlan: all of it. ArmStep: Algorithm 1's decision
// (status, action, reason, armOptimal) and the limited Eq. 36 arm step (ws.armStep) only, for
// the simulator, which checks the arm's rates itself (docs/theory.md, "The verified plan");
// when the action changes the platform's velocity, the plan's check shapes the platform's step
// alone (ws.fullArmStep zero: the arm's is the simulator's to check). σ's platform gradient is
// then computed only for scheme 3, and only in the components Parameters::platformStepAxes lets
// the step change (the others are zero).
enum class SuggestionExtent { VerifiedPlan, ArmStep };

// Algorithm 1 for one state, as a verified plan: the status, the action, the limited Eq. 36
// step scaled by the check (stepScale), and the σ and TOM_max one period on (ws.next) and
// along the horizon, with and without it. Every caller (CLI, GUI, simulator) uses this
// function. Returns ws.suggestion.
const Suggestion& suggestAvoidance(const Model& model, const Parameters& parameters,
                                   const State& state, AvoidanceWorkspace& ws);
// As above, `heldAvoidance` (one per joint) being the part of state.qd that earlier
// suggestions added (the simulator's closed loop): the Eq. 36 command replaces it.
const Suggestion& suggestAvoidance(const Model& model, const Parameters& parameters,
                                   const State& state, const Eigen::VectorXd& heldAvoidance,
                                   AvoidanceWorkspace& ws,
                                   SuggestionExtent extent = SuggestionExtent::VerifiedPlan);

// The check suggestAvoidance ends with: from the limited step (ws.fullArmStep and
// `platformStep`), the step scale and everything Suggestion lists after it, ws.next and
// ws.without. Exposed for the tests; the callers use suggestAvoidance.
void verifyPlan(const Model& model, const Parameters& parameters, const State& state,
                const Vec3& platformStep, AvoidanceWorkspace& ws);

// The warm start after `suggestion` (AvoidanceWorkspace::searchStart): one rung above the rung
// it accepted, so the scale may grow back by 2 a period; from the top after the whole step or
// none.
[[nodiscard]] double nextSearchStart(const Suggestion& suggestion);

// The state one period later with the suggestion followed: q + (qd + Δq̇)·Δt, qd + Δq̇,
// qdd (the state one period on, once the rate is reached: the task's accelerations); ξ + ξ̇·Δt + Δξ,
// ξ̇ + Δξ/Δt; heading + ω_z·Δt; slope, payload and tool wrench unchanged. q and ξ stay within their
// limits (one the task is already past is not made worse); Δt is parameters.period. `next`
// must be sized for the model (makeState). Applying a suggestion is this function: it gives
// exactly the state the suggestion predicted.
void advanceState(const Model& model, const Parameters& parameters, const State& state,
                  const Suggestion& suggestion, State& next);

// The state at `time` (>= one period) along the plan: the first period as advanceState,
// then the commanded joint rates held (q̈ = 0) and the platform's velocity going on at the
// state's acceleration ξ̇ within ξ_min … ξ_max; heading + ω_z·t. With jointRates and
// platformVelocityChange zero it is holding the current command.
void planStateAt(const Model& model, const Parameters& parameters, const State& state,
                 const Eigen::VectorXd& jointRates, const Vec3& platformVelocityChange, double time,
                 State& out);

}  // namespace tipover
