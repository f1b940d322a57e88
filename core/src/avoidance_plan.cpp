// The verified plan of a suggestion (docs/theory.md, "The verified plan"): the state one
// period on and along the horizon, and the step scale that keeps the plan no worse than
// holding the current command.
#include <algorithm>
#include <cmath>

#include "tipover/core/avoidance.hpp"

namespace tipover {
namespace {

// Halvings of the step after the linear estimate before the check settles on doing nothing.
constexpr int kMaxHalvings = 12;
// Samples along the horizon (fewer when the horizon has fewer periods); TOM_max along a held
// command varies smoothly, on the time scale of the arm's motion, not of the period.
constexpr int kHorizonSamples = 4;

double clampLenient(double value, double low, double high, double from) {
  return std::clamp(value, std::min(low, from), std::max(high, from));
}

struct Outcome {
  double sigma = 0.0;
  double tomMax = 0.0;
  TipOverStatus status = TipOverStatus::Safe;
  double horizonTomMax = 0.0;
  double horizonSigma = 0.0;
};

// σ and TOM_max one period on (in `next`, already advanced) and along the horizon. A trial
// of the line search evaluates `next` as a probe (its status is then left unset: completeTrial
// gives it to the trial accepted).
Outcome assess(const Model& model, const Parameters& parameters, const State& state,
               const Eigen::VectorXd& jointRates, const Vec3& platformStep, const State& next,
               AvoidanceWorkspace& ws, Eigen::VectorXd& tom, bool trial = false) {
  const Report& report = trial ? evaluateTipOverMoments(model, parameters, next, ws.evaluation)
                               : evaluate(model, parameters, next, ws.evaluation);
  Outcome outcome{report.sigma, report.tomMax, report.status, report.tomMax, report.sigma};
  for (int i = 0; i < model.axisCount(); ++i) tom[i] = report.tom[static_cast<std::size_t>(i)];
  const double horizon = parameters.horizon;
  if (horizon <= parameters.period) return outcome;
  const int samples =
      std::min(kHorizonSamples, static_cast<int>(std::ceil(horizon / parameters.period)));
  for (int j = 1; j <= samples; ++j) {
    planStateAt(model, parameters, state, jointRates, platformStep, horizon * j / samples,
                ws.along);
    const Report& along = evaluateTipOverMoments(model, parameters, ws.along, ws.evaluation);
    outcome.horizonTomMax = std::max(outcome.horizonTomMax, along.tomMax);
    outcome.horizonSigma = along.sigma;
  }
  return outcome;
}

// The status of the accepted trial, `next`: the rest of evaluate() on the loads still in
// ws.evaluation when no horizon sample came after them, else `next` evaluated again.
TipOverStatus completeTrial(const Model& model, const Parameters& parameters, const State& next,
                            AvoidanceWorkspace& ws) {
  return parameters.horizon > parameters.period
             ? evaluate(model, parameters, next, ws.evaluation).status
             : completeEvaluation(model, parameters, next, ws.evaluation).status;
}

void setStep(Suggestion& s, const Eigen::VectorXd& armStep, const Vec3& platformStep, double scale,
             double period) {
  s.stepScale = scale;
  s.jointRates = scale * armStep;
  s.platformVelocityChange = scale * platformStep;
  s.platformAcceleration = s.platformVelocityChange / period;
}

// Probe step, per unit of the step component: small enough that the period's rate change is
// linear in it (the Coriolis terms are quadratic), large against rounding.
constexpr double kReshapeProbe = 1e-4;
// How far below zero the reshaped step's first-order rise of the highest axis is put, as a
// fraction of |∂TOM_m/∂step ⊙ step| (each component's own share): a strict descent, so that the
// quadratic terms lose to it at some scale of the line search.
constexpr double kDescentFraction = 1e-2;
constexpr int kProjectionPasses = 20;

// The component values at `step` (joint rates, then the platform's velocity change).
void toSuggestion(const Eigen::Ref<const Eigen::VectorXd>& step, double scale, int joints,
                  Suggestion& s, double period) {
  s.jointRates = scale * step.head(joints);
  s.platformVelocityChange = scale * step.tail(3);
  s.platformAcceleration = s.platformVelocityChange / period;
}

// Reshapes the step so that, to first order, the highest axis one period on (without the
// step) falls and σ does not rise: ∂TOM/∂step and ∂σ/∂step by probing the one-period
// advance along each component the step moves (ws.step in, reshaped, out), then alternating
// projections onto those half-spaces and the box between zero and the step (which keeps every limit
// and every component's sign: each still moves against its σ gradient).
void reshapeStep(const Model& model, const Parameters& parameters, const State& state,
                 const Outcome& without, AvoidanceWorkspace& ws) {
  const int joints = model.jointCount();
  const int components = joints + 3;
  Eigen::VectorXd& step = ws.step;
  auto full = ws.reshape.col(0);
  auto probe = ws.reshape.col(1);
  auto rise = ws.reshape.col(2);
  auto sigmaGradient = ws.reshape.col(3);
  full = step;
  rise.setZero();
  sigmaGradient.setZero();
  Suggestion& s = ws.suggestion;
  Eigen::Index highest = 0;
  ws.tomWithout.maxCoeff(&highest);
  for (int c = 0; c < components; ++c) {
    if (full[c] == 0.0) continue;
    probe.setZero();
    probe[c] = kReshapeProbe;
    toSuggestion(probe, 1.0, joints, s, parameters.period);
    advanceState(model, parameters, state, s, ws.next);
    const Report& r = evaluateTipOverMoments(model, parameters, ws.next, ws.evaluation);
    rise[c] = (r.tom[static_cast<std::size_t>(highest)] - ws.tomWithout[highest]) / kReshapeProbe;
    sigmaGradient[c] = (r.sigma - without.sigma) / kReshapeProbe;
  }
  const double riseBound = -kDescentFraction * rise.cwiseProduct(full).norm();
  const double sigmaBound = -kDescentFraction * sigmaGradient.cwiseProduct(full).norm();
  for (int pass = 0; pass < kProjectionPasses; ++pass) {
    if (const double excess = rise.dot(step) - riseBound; excess > 0.0 && rise.squaredNorm() > 0.0)
      step -= excess / rise.squaredNorm() * rise;
    if (const double excess = sigmaGradient.dot(step) - sigmaBound;
        excess > 0.0 && sigmaGradient.squaredNorm() > 0.0)
      step -= excess / sigmaGradient.squaredNorm() * sigmaGradient;
    step = step.cwiseMax(full.cwiseMin(0.0)).cwiseMin(full.cwiseMax(0.0));
  }
}

// What a trial must not exceed: doing nothing's TOM_max one period on, the larger of σ now and
// σ doing nothing, and doing nothing's highest TOM_max along the horizon.
struct Acceptance {
  double tomMax;
  double sigma;
  double horizonTomMax;
};

// The reshaped step's smallest scale: 2^−(kMaxHalvings − 1), the whole step's trial being the
// first of kMaxHalvings + 1.
const double kSmallestScale = std::ldexp(1.0, -(kMaxHalvings - 1));

// One trial of the line search: ws.step scaled by `scale` into the suggestion and ws.next,
// assessed; true, with `chosen` its outcome (status completed), if it passes `acceptance`.
bool tryScale(const Model& model, const Parameters& parameters, const State& state, double scale,
              const Acceptance& acceptance, AvoidanceWorkspace& ws, Outcome& chosen) {
  Suggestion& s = ws.suggestion;
  toSuggestion(ws.step, scale, model.jointCount(), s, parameters.period);
  s.stepScale = scale;
  advanceState(model, parameters, state, s, ws.next);
  const Outcome trial = assess(model, parameters, state, s.jointRates, s.platformVelocityChange,
                               ws.next, ws, ws.deltaTomPlus, true);
  if (trial.tomMax > acceptance.tomMax || trial.sigma > acceptance.sigma ||
      trial.horizonTomMax > acceptance.horizonTomMax)
    return false;
  chosen = trial;
  chosen.status = completeTrial(model, parameters, ws.next, ws);
  return true;
}

}  // namespace

void advanceState(const Model& model, const Parameters& parameters, const State& state,
                  const Suggestion& suggestion, State& next) {
  planStateAt(model, parameters, state, suggestion.jointRates, suggestion.platformVelocityChange,
              parameters.period, next);
}

void planStateAt(const Model& model, const Parameters& parameters, const State& state,
                 const Eigen::VectorXd& jointRates, const Vec3& platformVelocityChange, double time,
                 State& out) {
  // The first period (advanceState).
  const double period = parameters.period;
  out.qd = state.qd + jointRates;
  for (int i = 0; i < model.jointCount(); ++i) {
    // The step was limited to reach a position limit at most; the clamp removes rounding.
    const ArmJoint& joint = model.joints()[i];
    out.q[i] = clampLenient(state.q[i] + out.qd[i] * period, joint.lowerLimit, joint.upperLimit,
                            state.q[i]);
  }
  out.qdd = state.qdd;
  const PlatformMotion& motion = state.platform;
  for (int k = 0; k < 3; ++k) {
    const double taskVelocity = motion.velocity[k] + motion.acceleration[k] * period;
    out.platform.velocity[k] =
        clampLenient(taskVelocity + platformVelocityChange[k], parameters.platformVelocityMin[k],
                     parameters.platformVelocityMax[k], taskVelocity);
  }
  out.platform.acceleration = motion.acceleration + platformVelocityChange / period;
  out.slope = state.slope;
  out.heading = state.heading + motion.velocity.z() * period;
  out.payload = state.payload;
  out.toolWrench = state.toolWrench;
  const double rest = time - period;
  if (rest <= 0.0) return;
  // After the first period: the commanded rates held, the platform at the state's acceleration.
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[i];
    out.q[i] =
        clampLenient(out.q[i] + out.qd[i] * rest, joint.lowerLimit, joint.upperLimit, out.q[i]);
  }
  out.qdd.setZero();
  out.heading += out.platform.velocity.z() * rest;
  for (int k = 0; k < 3; ++k) {
    const double from = out.platform.velocity[k];
    const double velocity =
        clampLenient(from + state.platform.acceleration[k] * rest,
                     parameters.platformVelocityMin[k], parameters.platformVelocityMax[k], from);
    out.platform.acceleration[k] = velocity == from + state.platform.acceleration[k] * rest
                                       ? state.platform.acceleration[k]
                                       : 0.0;
    out.platform.velocity[k] = velocity;
  }
}

void verifyPlan(const Model& model, const Parameters& parameters, const State& state,
                const Vec3& platformStep, AvoidanceWorkspace& ws) {
  Suggestion& s = ws.suggestion;
  const double period = parameters.period;
  const int joints = model.jointCount();
  ws.zeroRates.setZero();
  setStep(s, ws.zeroRates, Vec3::Zero(), 0.0, period);
  advanceState(model, parameters, state, s, ws.without);
  const Outcome without =
      assess(model, parameters, state, ws.zeroRates, Vec3::Zero(), ws.without, ws, ws.tomWithout);
  s.withoutSigma = without.sigma;
  s.withoutTomMax = without.tomMax;
  s.horizonTomMaxWithout = without.horizonTomMax;
  s.horizonSigmaWithout = without.horizonSigma;
  const Acceptance acceptance{without.tomMax, std::max(s.sigma, without.sigma),
                              without.horizonTomMax};

  // The largest rung no worse than doing nothing (docs/theory.md, "The verified plan"): the
  // Eq. 36 step whole, else reshaped (reshapeStep) and scaled by 1, 1/2, 1/4, ... (a line
  // search), from the rung ws.searchStart names down.
  Eigen::VectorXd& step = ws.step;
  step.head(joints) = ws.fullArmStep;
  step.tail<3>() = platformStep;
  Outcome chosen = without;
  s.reshaped = false;
  bool accepted = false;
  if (!step.isZero(0.0)) {
    const bool wholeFirst = ws.searchStart > 1.0;
    accepted = wholeFirst && tryScale(model, parameters, state, 1.0, acceptance, ws, chosen);
    if (!accepted) {
      reshapeStep(model, parameters, state, without, ws);
      s.reshaped = true;
      // The reshaped step at scale 1 is the whole step again when the reshape left it as it
      // was: that trial has just failed.
      const bool unchanged = wholeFirst && step == ws.reshape.col(0);
      double scale = unchanged ? 0.5 : std::min(1.0, ws.searchStart);
      for (; !accepted && scale >= kSmallestScale && !step.isZero(0.0); scale /= 2.0)
        accepted = tryScale(model, parameters, state, scale, acceptance, ws, chosen);
    }
  }
  if (!accepted) {
    setStep(s, ws.zeroRates, Vec3::Zero(), 0.0, period);
    s.reshaped = false;
    ws.next = ws.without;
  }
  s.expectedSigma = chosen.sigma;
  s.expectedTomMax = chosen.tomMax;
  s.expectedStatus = chosen.status;
  s.horizonTomMax = chosen.horizonTomMax;
  s.horizonSigma = chosen.horizonSigma;
}

double nextSearchStart(const Suggestion& suggestion) {
  if (suggestion.stepScale == 0.0) return kWholeStepFirst;
  return suggestion.reshaped ? 2.0 * suggestion.stepScale : kWholeStepFirst;
}

}  // namespace tipover
