#include "tipover/core/avoidance.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace tipover {
namespace {

// Central-difference step for the joints (rad or m). The error of (f(q+h) − f(q−h))/2h is
// h²/6·|f'''| (truncation) plus about δ/h (rounding, δ the absolute rounding error of f).
// We difference ΔTOM (|ΔTOM| up to ~1e3 N·m, δ ≈ 1e3 · 1e-16 · a few ≈ 1e-13 N·m) and form
// ∂σ/∂q = Σ ΔTOM_i ∂ΔTOM_i/∂q afterwards; ΔTOM is a sum of sines and cosines of q times the
// arm's moments, so |f'''| is of the order of those moments, ~1e2 N·m. The optimum
// h = (3δ/|f'''|)^(1/3) ≈ 1.5e-5; at 1e-5 the error is ~1e-8 N·m/rad, 1e-10 of a typical
// ∂ΔTOM/∂q (~1e2). Differencing σ (~1e4 N²·m², δ ≈ 1e-11, |σ'''| ~ 1e5) gives the same
// h ≈ 7e-6; with ΔTOM the gradient keeps the Jacobian, which the platform step needs.
constexpr double kJointStep = 1e-5;

// The platform's probe changes the velocity commanded for the next period by h and the
// acceleration over the period by h/Δt. Every load is a polynomial of degree two in each
// component of ξ and linear in ξ̇ (centripetal ω_z², Coriolis ω_z v, d'Alembert ξ̇), so ΔTOM
// is a quadratic in the probe and the central difference has no truncation error at all; only
// rounding remains, δ/h, which favours a large step. h = Δt · 1 m/s² probes with an
// acceleration of 1 m/s² (1 rad/s² for ω_z), a load change of ~1e2 N·m against δ ≈ 1e-13.
constexpr double kPlatformProbeAcceleration = 1.0;

// ΔTOM (Eq. 34) at `state` into `deltaTom`.
void evaluateDeltaTom(const Model& model, const Parameters& parameters, const State& state,
                      Workspace& ws, Eigen::Ref<Eigen::VectorXd> deltaTom) {
  const Report& report = evaluateTipOverMoments(model, parameters, state, ws);
  for (int i = 0; i < model.axisCount(); ++i) deltaTom[i] = report.deltaTom[i];
}

// The change of the joint rates to the Eq. 36 command (qd − held) − k ∂σ/∂q, limited:
// |qd + Δq̇| within the velocity limit, q + (qd + Δq̇)·Δt within the position limits, a
// limit already broken by qd not made worse.
void limitedArmStep(const Model& model, const Parameters& parameters, const State& state,
                    const Eigen::VectorXd& held, const Eigen::VectorXd& gradient,
                    Eigen::VectorXd& step) {
  const double period = parameters.period;
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[i];
    const double rate = state.qd[i];
    const double low =
        std::min(std::max(-joint.velocityLimit, (joint.lowerLimit - state.q[i]) / period), rate);
    const double high =
        std::max(std::min(joint.velocityLimit, (joint.upperLimit - state.q[i]) / period), rate);
    const double wanted = rate - held[i] - parameters.jointGains[i] * gradient[i];  // Eq. 36
    step[i] = std::clamp(wanted, low, high) - rate;
  }
}

// The velocity change the Eq. 36 step adds over one period, limited to [ξ_min, ξ_max].
// Eq. 36, ξ̇ = −K ∂σ/∂ξ, is a gradient flow; the explicit step Δξ = −K Δt g diverges here
// because σ's curvature in ξ_next is (1/Δt²)·JᵀJ (the d'Alembert loads of the implied
// acceleration). We take the implicit (backward Euler) step of the same flow on σ's
// Gauss–Newton model, Δξ = −K Δt (g + JᵀJ Δξ), i.e. Δξ = −(I + Δt K JᵀJ)⁻¹ Δt K g: equal to
// the explicit step while Δt K JᵀJ ≪ I, never overshooting otherwise (docs/theory.md).
// A component the platform step may not change (Parameters::platformStepAxes) has its gain
// zeroed, so the solve keeps it at zero; the acceleration over the period, ξ̇ + Δξ/Δt, is
// then clamped to the acceleration limits (or to |ξ̇| where the task already passes them).
Vec3 limitedPlatformStep(const Parameters& limits, const State& state,
                         const Eigen::Matrix<double, Eigen::Dynamic, 3>& jacobian,
                         const Vec3& gradient) {
  const double period = limits.period;
  const Vec3 gains = limits.platformGains.cwiseProduct(platformStepMask(limits.platformStepAxes));
  const Mat3 gainTimesPeriod = (gains * period).asDiagonal();
  const Mat3 system = Mat3::Identity() + gainTimesPeriod * (jacobian.transpose() * jacobian);
  const Vec3 wanted = -system.partialPivLu().solve(gainTimesPeriod * gradient);

  const PlatformMotion& motion = state.platform;
  const Vec3 taskVelocity = motion.velocity + motion.acceleration * period;
  Vec3 step;
  for (int k = 0; k < 3; ++k) {
    const double low = std::min(limits.platformVelocityMin[k], taskVelocity[k]);
    const double high = std::max(limits.platformVelocityMax[k], taskVelocity[k]);
    step[k] = std::clamp(taskVelocity[k] + wanted[k], low, high) - taskVelocity[k];
    const double task = motion.acceleration[k];
    const double bound = std::max(limits.platformAccelerationLimit[k], std::abs(task));
    step[k] = (std::clamp(task + step[k] / period, -bound, bound) - task) * period;
  }
  return step;
}

// ∂ΔTOM/∂ξ_next and σ's platform gradient (computeSigmaGradients), probing only the components
// where `components` is nonzero; the others' columns are zero. ws.probe is `state` on entry.
void computePlatformGradient(const Model& model, const Parameters& parameters, const State& state,
                             AvoidanceWorkspace& ws, const Vec3& components) {
  Suggestion& s = ws.suggestion;
  // ∂ΔTOM/∂ξ_next: the commanded velocity and, with it, the acceleration over the period.
  const double velocityStep = kPlatformProbeAcceleration * parameters.period;
  for (int k = 0; k < 3; ++k) {
    if (components[k] == 0.0) {
      ws.deltaTomJacobianXi.col(k).setZero();
      continue;
    }
    ws.probe.platform.velocity[k] = state.platform.velocity[k] + velocityStep;
    ws.probe.platform.acceleration[k] = state.platform.acceleration[k] + kPlatformProbeAcceleration;
    evaluateDeltaTom(model, parameters, ws.probe, ws.evaluation, ws.deltaTomPlus);
    ws.probe.platform.velocity[k] = state.platform.velocity[k] - velocityStep;
    ws.probe.platform.acceleration[k] = state.platform.acceleration[k] - kPlatformProbeAcceleration;
    evaluateDeltaTom(model, parameters, ws.probe, ws.evaluation, ws.deltaTomJacobianXi.col(k));
    ws.deltaTomJacobianXi.col(k) =
        (ws.deltaTomPlus - ws.deltaTomJacobianXi.col(k)) / (2.0 * velocityStep);
    ws.probe.platform.velocity[k] = state.platform.velocity[k];
    ws.probe.platform.acceleration[k] = state.platform.acceleration[k];
  }
  s.sigmaGradientXi.noalias() = ws.deltaTomJacobianXi.transpose() * ws.deltaTom;
}

}  // namespace

const Report& evaluateTipOverMoments(const Model& model, const Parameters& parameters,
                                     const State& state, Workspace& ws) {
  computeArmLoadsReusing(model, state, ws);
  computePlatformLoads(model, state, ws);
  computeTipOverMoments(model, parameters, ws);
  return ws.report;
}

const Report& completeEvaluation(const Model& model, const Parameters& parameters,
                                 const State& state, Workspace& ws) {
  computeWheelTerrain(model, parameters, state, ws);
  computeTipOverMoments(model, parameters, ws);  // again, for the status with the traction
  computeStabilityCriteria(model, ws);
  return ws.report;
}

const char* toString(AvoidanceAction action) {
  switch (action) {
    case AvoidanceAction::Continue:
      return "continue";
    case AvoidanceAction::AdjustArm:
      return "adjust arm";
    case AvoidanceAction::AdjustPlatform:
      return "adjust platform velocity";
    case AvoidanceAction::Stop:
      return "stop";
    case AvoidanceAction::AdjustArmAndPlatform:
      return "adjust arm and platform velocity";
  }
  return "unknown";
}

const char* toString(AvoidanceReason reason) {
  switch (reason) {
    case AvoidanceReason::MarginAboveTom2:
      return "TOM_max is below TOM_2: nothing to do";
    case AvoidanceReason::TractionLacking:
      return "the ground cannot supply the traction needed: stop";
    case AvoidanceReason::PastTom1:
      return "TOM_max exceeds TOM_1: stop";
    case AvoidanceReason::SchemeHoldsArm:
      return "avoidance is due, but the scheme holds the arm";
    case AvoidanceReason::ArmNotOptimal:
      return "the arm can still lower the TOM transfer: adjusting it";
    case AvoidanceReason::ArmOptimal:
      return "the arm is in its optimal configuration: changing the platform's velocity";
    case AvoidanceReason::ArmOptimalSchemeHoldsPlatform:
      return "the arm is in its optimal configuration, and the scheme does not change the "
             "platform's velocity";
    case AvoidanceReason::ArmAndPlatform:
      return "adjusting the arm and the platform's velocity together (scheme 3)";
  }
  return "unknown";
}

AvoidanceWorkspace makeAvoidanceWorkspace(const Model& model) {
  const int joints = model.jointCount();
  const int axes = model.axisCount();
  AvoidanceWorkspace ws;
  ws.evaluation = makeWorkspace(model);
  ws.probe = makeState(model);
  ws.next = makeState(model);
  ws.without = makeState(model);
  ws.along = makeState(model);
  ws.held = Eigen::VectorXd::Zero(joints);
  ws.fullArmStep = Eigen::VectorXd::Zero(joints);
  ws.tomWithout = Eigen::VectorXd::Zero(axes);
  ws.step = Eigen::VectorXd::Zero(joints + 3);
  ws.reshape = Eigen::MatrixXd::Zero(joints + 3, 4);
  ws.deltaTomJacobianQ = Eigen::MatrixXd::Zero(axes, joints);
  ws.deltaTomJacobianXi = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(axes, 3);
  ws.deltaTom = Eigen::VectorXd::Zero(axes);
  ws.deltaTomPlus = Eigen::VectorXd::Zero(axes);
  ws.armStep = Eigen::VectorXd::Zero(joints);
  ws.zeroRates = Eigen::VectorXd::Zero(joints);
  ws.suggestion.jointRates = Eigen::VectorXd::Zero(joints);
  ws.suggestion.sigmaGradientQ = Eigen::VectorXd::Zero(joints);
  return ws;
}

void computeSigmaGradients(const Model& model, const Parameters& parameters, const State& state,
                           AvoidanceWorkspace& ws, bool platform) {
  requireFits(model, state, ws.evaluation, "computeSigmaGradients");
  if (ws.armStep.size() != model.jointCount() || ws.deltaTom.size() != model.axisCount()) {
    throw std::invalid_argument(
        "computeSigmaGradients: the avoidance workspace was made for " +
        std::to_string(ws.armStep.size()) + " joints and " + std::to_string(ws.deltaTom.size()) +
        " axes, the model has " + std::to_string(model.jointCount()) + " and " +
        std::to_string(model.axisCount()) + "; make it with makeAvoidanceWorkspace");
  }
  if (static_cast<int>(parameters.jointGains.size()) != model.jointCount()) {
    throw std::invalid_argument("computeSigmaGradients: the parameters have " +
                                std::to_string(parameters.jointGains.size()) +
                                " joint gains, the model has " +
                                std::to_string(model.jointCount()) + " joints");
  }
  Suggestion& s = ws.suggestion;
  const Report& report = evaluate(model, parameters, state, ws.evaluation);
  s.sigma = report.sigma;
  s.tomMax = report.tomMax;
  s.status = report.status;
  s.statusReason = report.reason;
  for (int i = 0; i < model.axisCount(); ++i) ws.deltaTom[i] = report.deltaTom[i];

  // ∂ΔTOM/∂q_j by central differences; ∂σ/∂q = Jᵀ ΔTOM since σ = ½ ‖ΔTOM‖² (Eq. 35).
  ws.probe = state;
  for (int j = 0; j < model.jointCount(); ++j) {
    ws.probe.q[j] = state.q[j] + kJointStep;
    evaluateDeltaTom(model, parameters, ws.probe, ws.evaluation, ws.deltaTomPlus);
    ws.probe.q[j] = state.q[j] - kJointStep;
    evaluateDeltaTom(model, parameters, ws.probe, ws.evaluation, ws.deltaTomJacobianQ.col(j));
    ws.deltaTomJacobianQ.col(j) =
        (ws.deltaTomPlus - ws.deltaTomJacobianQ.col(j)) / (2.0 * kJointStep);
    ws.probe.q[j] = state.q[j];
  }
  s.sigmaGradientQ.noalias() = ws.deltaTomJacobianQ.transpose() * ws.deltaTom;
  if (platform) computePlatformGradient(model, parameters, state, ws, Vec3::Ones());
}

const Suggestion& suggestAvoidance(const Model& model, const Parameters& parameters,
                                   const State& state, AvoidanceWorkspace& ws) {
  ws.held.setZero();
  return suggestAvoidance(model, parameters, state, ws.held, ws);
}

const Suggestion& suggestAvoidance(const Model& model, const Parameters& parameters,
                                   const State& state, const Eigen::VectorXd& heldAvoidance,
                                   AvoidanceWorkspace& ws, SuggestionExtent extent) {
  const bool scheme3 = parameters.scheme == AvoidanceScheme::ArmAndPlatform;
  computeSigmaGradients(model, parameters, state, ws, extent == SuggestionExtent::VerifiedPlan);
  // For the simulator, only the components the platform step may change.
  if (extent == SuggestionExtent::ArmStep && scheme3) {
    computePlatformGradient(model, parameters, state, ws,
                            platformStepMask(parameters.platformStepAxes));
  }
  if (heldAvoidance.size() != model.jointCount()) {
    throw std::invalid_argument("suggestAvoidance: " + std::to_string(heldAvoidance.size()) +
                                " held avoidance rates, the model has " +
                                std::to_string(model.jointCount()) + " joints");
  }
  Suggestion& s = ws.suggestion;

  // Algorithm 1, line 9: the arm is optimal when its limited step can hardly lower σ.
  limitedArmStep(model, parameters, state, heldAvoidance, s.sigmaGradientQ, ws.armStep);
  s.armDecreaseRate = -s.sigmaGradientQ.dot(ws.armStep);
  s.armOptimal = s.armDecreaseRate < parameters.armOptimalRate * s.sigma;

  // Algorithm 1: traction and TOM_1 stop, below TOM_2 the task goes on, inside the band the
  // arm (scheme 2), the arm and the platform together (scheme 3), or, sequentially, the arm
  // first and the platform only once the arm is optimal.
  ws.fullArmStep.setZero();
  Vec3 platformStep = Vec3::Zero();
  if (s.status == TipOverStatus::Stop) {
    s.action = AvoidanceAction::Stop;
    s.reason = s.statusReason == StatusReason::TractionLacking ? AvoidanceReason::TractionLacking
                                                               : AvoidanceReason::PastTom1;
  } else if (s.status == TipOverStatus::Safe) {
    s.action = AvoidanceAction::Continue;
    s.reason = AvoidanceReason::MarginAboveTom2;
  } else if (parameters.scheme == AvoidanceScheme::None) {
    s.action = AvoidanceAction::Continue;
    s.reason = AvoidanceReason::SchemeHoldsArm;
  } else if (scheme3 && !parameters.sequential) {
    s.action = AvoidanceAction::AdjustArmAndPlatform;
    s.reason = AvoidanceReason::ArmAndPlatform;
    ws.fullArmStep = ws.armStep;
    platformStep = limitedPlatformStep(parameters, state, ws.deltaTomJacobianXi, s.sigmaGradientXi);
  } else if (!s.armOptimal || !scheme3) {
    s.action = AvoidanceAction::AdjustArm;
    s.reason = s.armOptimal ? AvoidanceReason::ArmOptimalSchemeHoldsPlatform
                            : AvoidanceReason::ArmNotOptimal;
    ws.fullArmStep = ws.armStep;
  } else {
    s.action = AvoidanceAction::AdjustPlatform;
    s.reason = AvoidanceReason::ArmOptimal;
    platformStep = limitedPlatformStep(parameters, state, ws.deltaTomJacobianXi, s.sigmaGradientXi);
  }
  const bool platformChanges = s.action == AvoidanceAction::AdjustPlatform ||
                               s.action == AvoidanceAction::AdjustArmAndPlatform;
  // The simulator shapes the arm's rates itself (SuggestionExtent::ArmStep): its plan checks
  // the platform's step alone, the one it applies as the check scales it.
  if (extent == SuggestionExtent::ArmStep && platformChanges) ws.fullArmStep.setZero();
  if (extent == SuggestionExtent::VerifiedPlan || platformChanges)
    verifyPlan(model, parameters, state, platformStep, ws);
  return s;
}

}  // namespace tipover
