#include "tipover/core/recovery.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tipover {
namespace {

constexpr std::array<double, 5> kDecelerationFractions = {0.0, 0.25, 0.5, 0.75, 1.0};
constexpr std::array<double, 4> kArmFractions = {0.0, 0.25, 0.5, 1.0};

struct Motion {
  double velocity = 0.0;
  double acceleration = 0.0;
  double distance = 0.0;  // ∫ velocity
};

// One component of the platform at time t: its acceleration goes from a0 to `target` at the
// jerk limit, then stays; at standstill it stops (velocity and acceleration zero), never
// reversing through zero speed.
Motion platformAt(double v0, double a0, double target, double jerk, double t) {
  const double j = target >= a0 ? jerk : -jerk;
  const double ramp = std::abs(target - a0) / jerk;
  const auto at = [&](double s) {
    const double r = std::min(s, ramp), rest = std::max(s - ramp, 0.0);
    const double v1 = v0 + a0 * r + 0.5 * j * r * r;
    return Motion{
        v1 + target * rest, s <= ramp ? a0 + j * s : target,
        v0 * r + 0.5 * a0 * r * r + j * r * r * r / 6.0 + v1 * rest + 0.5 * target * rest * rest};
  };
  if (v0 == 0.0) return Motion{};
  // The first time the velocity reaches zero: in the ramp (½ j s² + a0 s + v0 = 0) or after it.
  double standstill = std::numeric_limits<double>::infinity();
  const double disc = a0 * a0 - 2.0 * j * v0;
  if (disc >= 0.0) {
    for (double sign : {-1.0, 1.0}) {
      const double s = (-a0 + sign * std::sqrt(disc)) / j;
      if (s > 0.0 && s <= ramp) standstill = std::min(standstill, s);
    }
  }
  if (!std::isfinite(standstill)) {
    const Motion end = at(ramp);
    if (end.velocity * v0 > 0.0 && target * v0 < 0.0) standstill = ramp - end.velocity / target;
  }
  if (t < standstill) return at(t);
  Motion stopped = at(standstill);
  stopped.velocity = stopped.acceleration = 0.0;
  return stopped;
}

// One candidate along the horizon: the first sample from which TOM_max stays below TOM_1
// (traction enough) to the horizon's end, and TOM_max there; else its lowest TOM_max. The
// highest TOM_max along the whole horizon in both.
void assessCandidate(const Model& model, const Parameters& parameters, const State& state,
                     RecoveryWorkspace& ws) {
  RecoveryPlan& c = ws.candidate;
  c.reachesSafe = false;
  c.tomMax = std::numeric_limits<double>::infinity();
  c.peakTomMax = -std::numeric_limits<double>::infinity();
  double lowest = c.tomMax, lowestTime = 0.0;
  const int samples = static_cast<int>(std::lround(kRecoveryHorizon / kRecoverySampleTime));
  for (int n = 1; n <= samples; ++n) {
    const double time = n * kRecoverySampleTime;
    recoveryStateAt(model, parameters, state, c, time, ws.sample);
    const Report& r = evaluate(model, parameters, ws.sample, ws.avoidance.evaluation);
    c.peakTomMax = std::max(c.peakTomMax, r.tomMax);
    if (r.tomMax < lowest) lowest = r.tomMax, lowestTime = time;
    const bool safe = r.tomMax < parameters.margins.tom1 && r.status != TipOverStatus::Stop;
    if (safe && !c.reachesSafe) c.reachesSafe = true, c.time = time, c.tomMax = r.tomMax;
    if (!safe) c.reachesSafe = false;
  }
  if (!c.reachesSafe) c.time = lowestTime, c.tomMax = lowest;
}

// Whether candidate `a` is better than the plan kept so far `b`.
bool better(const RecoveryPlan& a, const RecoveryPlan& b) {
  if (a.reachesSafe != b.reachesSafe) return a.reachesSafe;
  if (a.reachesSafe) return a.time < b.time || (a.time == b.time && a.tomMax < b.tomMax);
  return a.peakTomMax < b.peakTomMax || (a.peakTomMax == b.peakTomMax && a.tomMax < b.tomMax);
}

}  // namespace

RecoveryWorkspace makeRecoveryWorkspace(const Model& model) {
  RecoveryWorkspace ws;
  ws.avoidance = makeAvoidanceWorkspace(model);
  ws.sample = makeState(model);
  ws.direction = Eigen::VectorXd::Zero(model.jointCount());
  ws.candidate.jointRates = Eigen::VectorXd::Zero(model.jointCount());
  ws.plan.jointRates = Eigen::VectorXd::Zero(model.jointCount());
  return ws;
}

void recoveryStateAt(const Model& model, const Parameters& parameters, const State& state,
                     const RecoveryPlan& plan, double time, State& out) {
  out = state;
  // The arm: its rates go linearly to the plan's in kArmRampTime, q within its limits.
  const double ramp = std::min(time, kArmRampTime);
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[i];
    const double change = plan.jointRates[i] - state.qd[i];
    const double q = state.q[i] + state.qd[i] * time + change * ramp * ramp / (2 * kArmRampTime) +
                     change * ramp / kArmRampTime * (time - ramp);
    out.q[i] = std::clamp(q, joint.lowerLimit, joint.upperLimit);
    const bool held = out.q[i] != q;
    out.qd[i] = held ? 0.0 : state.qd[i] + change * ramp / kArmRampTime;
    out.qdd[i] = held || time >= kArmRampTime ? 0.0 : change / kArmRampTime;
  }
  // The platform: the axes the step may change go to the target deceleration; the others keep
  // their velocity.
  const Vec3 mask = platformStepMask(parameters.platformStepAxes);
  for (int k = 0; k < 3; ++k) {
    const double v0 = state.platform.velocity[k];
    const Motion m =
        mask[k] != 0.0 ? platformAt(v0, state.platform.acceleration[k], plan.targetAcceleration[k],
                                    parameters.platformJerkLimit[k], time)
                       : Motion{v0, 0.0, v0 * time};
    out.platform.velocity[k] = m.velocity;
    out.platform.acceleration[k] = m.acceleration;
    if (k == 2) out.heading = state.heading + m.distance;
  }
}

const RecoveryPlan& planRecovery(const Model& model, const Parameters& parameters,
                                 const State& state, RecoveryWorkspace& ws) {
  computeSigmaGradients(model, parameters, state, ws.avoidance);
  const Suggestion& now = ws.avoidance.suggestion;
  RecoveryPlan& plan = ws.plan;
  plan = RecoveryPlan{};
  plan.jointRates = Eigen::VectorXd::Zero(model.jointCount());
  plan.needed = now.status == TipOverStatus::Stop;
  if (!plan.needed) return plan;
  // −∂σ/∂q scaled so that the joint nearest its rate limit reaches it.
  double ratio = 0.0;
  for (int i = 0; i < model.jointCount(); ++i)
    ratio = std::max(ratio, std::abs(now.sigmaGradientQ[i]) / model.joints()[i].velocityLimit);
  ws.direction = ratio > 0.0 ? Eigen::VectorXd(-now.sigmaGradientQ / ratio)
                             : Eigen::VectorXd::Zero(model.jointCount());
  bool first = true;
  for (double deceleration : kDecelerationFractions) {
    for (double arm : kArmFractions) {
      RecoveryPlan& c = ws.candidate;
      c.needed = true;
      c.decelerationFraction = deceleration;
      c.armFraction = arm;
      for (int k = 0; k < 3; ++k) {
        const double v = state.platform.velocity[k];
        c.targetAcceleration[k] = (v > 0.0   ? -1.0
                                   : v < 0.0 ? 1.0
                                             : 0.0) *
                                  deceleration * parameters.platformAccelerationLimit[k];
      }
      c.jointRates = arm * ws.direction;
      assessCandidate(model, parameters, state, ws);
      if (first || better(c, plan)) plan = c;
      first = false;
    }
  }
  return plan;
}

}  // namespace tipover
