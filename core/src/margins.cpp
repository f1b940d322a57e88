#include "tipover/core/margins.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tipover {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
using Thresholds = std::array<double, kMarginThresholdCount>;

// The TOMs do not depend on the parameters; computeTipOverMoments reads only their margins,
// for a status that is not used here.
const Parameters kStatusOnly{};

// TOM about every axis of `state` (Eqs. 7–11, 24–33 and 30–31): the steps of evaluate() that
// the tip-over moments need. The status it sets is not used (traction is not computed).
void computeToms(const Model& model, const State& state, Workspace& ws) {
  computeArmKinematics(model, state, ws);
  computeArmBaseWrench(model, state, ws);
  computePlatformLoads(model, state, ws);
  computeTipOverMoments(model, kStatusOnly, ws);
}

// The TOM per axis of the state changed by `edit`, into ws.probeTom.
template <typename Edit>
void probe(const Model& model, const State& state, MarginWorkspace& ws, Edit edit) {
  ws.probe = state;
  edit(ws.probe);
  computeToms(model, ws.probe, ws.evaluation);
  ws.probeTom = ws.evaluation.report.tom;
}

// The smallest root x > 0 of c2 x² + c1 x + c0 with c0 < 0, +inf when there is none; the
// cancellation-free form (roots q / c2 and c0 / q).
double firstRoot(double c0, double c1, double c2) {
  if (c2 == 0.0) return c1 > 0.0 ? -c0 / c1 : kInfinity;
  const double discriminant = c1 * c1 - 4.0 * c2 * c0;
  if (discriminant < 0.0) return kInfinity;  // c2 < 0 and the parabola stays below
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
  double root = kInfinity;
  for (const double candidate : {q / c2, c0 / q}) {
    if (candidate > 0.0 && candidate < root) root = candidate;
  }
  return root;
}

// For each threshold t, the smallest x in (0, xMax] at which some axis reaches it:
// c0 + sign·c1 x + c2 x² = t (1 + weight x²). weight 1 is the tangent half-angle form of a
// slope; 0 everything else. Sets status, change (= x) and axis.
MarginSet firstCrossings(const std::vector<AxisPolynomial>& polynomial,
                         const Thresholds& thresholds, double sign, double weight, double xMax) {
  MarginSet set;
  for (int k = 0; k < kMarginThresholdCount; ++k) {
    const double t = thresholds[k];
    double best = kInfinity;
    int axis = -1;
    bool passed = false;
    for (std::size_t i = 0; i < polynomial.size() && !passed; ++i) {
      const AxisPolynomial& p = polynomial[i];
      passed = p.c0 >= t;
      const double root = passed ? 0.0 : firstRoot(p.c0 - t, sign * p.c1, p.c2 - weight * t);
      if (root < best) {
        best = root;
        axis = static_cast<int>(i);
      }
    }
    Margin& margin = set[k];
    if (passed) {
      margin.status = MarginStatus::AlreadyPassed;
    } else if (best <= xMax) {
      margin = {MarginStatus::Bounded, best, best, axis};
    } else {
      margin.status = MarginStatus::Unbounded;
    }
  }
  return set;
}

// value = x0 + sign · change for every bounded margin.
MarginSet valued(MarginSet set, double x0, double sign) {
  for (Margin& margin : set) {
    if (margin.status == MarginStatus::Bounded) margin.value = x0 + sign * margin.change;
  }
  return set;
}

// The margins along ws.polynomial one way (sign ±1) from x0, within the range.
MarginSet along(const MarginWorkspace& ws, double sign, double range, double x0) {
  return valued(firstCrossings(ws.polynomial, ws.margins.thresholds, sign, 0.0, range), x0, sign);
}

// A quantity TOM is affine in (payload mass, tool force, platform acceleration): one probe at
// the end of the range gives the slopes exactly, TOM_i = T_i + b_i Δ.
template <typename Edit>
void fitAffine(const Model& model, const State& state, MarginWorkspace& ws, double range,
               Edit edit) {
  probe(model, state, ws, edit);
  for (std::size_t i = 0; i < ws.tom.size(); ++i)
    ws.polynomial[i] = {ws.tom[i], (ws.probeTom[i] - ws.tom[i]) / range, 0.0};
}

void payloadAndToolForce(const Model& model, const State& state, const MarginOptions& options,
                         MarginWorkspace& ws) {
  Margins& m = ws.margins;
  const double massRange = options.payloadRange;
  for (int t = 0; t < model.toolCount(); ++t) {
    fitAffine(model, state, ws, massRange, [&](State& s) { payloadAt(s, t).mass += massRange; });
    MarginSet& set = t == 0 ? m.payloadMass : m.otherPayloadMass[static_cast<std::size_t>(t - 1)];
    set = along(ws, 1.0, massRange, payloadAt(state, t).mass);
  }

  // The direction is given in frame M; the state's tool wrench is in the tool link's frame.
  computeBodyPoses(model, state, ws.evaluation);
  const Mat3& toolInM = ws.evaluation.toolPose.rotation;
  const Vec3 direction = options.toolForceDirection.normalized();
  const Vec3 inTool = toolInM.transpose() * direction;
  const double forceRange = options.toolForceRange;
  fitAffine(model, state, ws, forceRange,
            [&](State& s) { s.toolWrench.head<3>() += forceRange * inTool; });
  m.toolForce = along(ws, 1.0, forceRange, (toolInM * state.toolWrench.head<3>()).dot(direction));
}

// ξ̇_x and ξ̇_y, each both ways, all else held (the Coriolis term ω_z × v of Eq. 18 is fixed).
void platformAcceleration(const Model& model, const State& state, const MarginOptions& options,
                          MarginWorkspace& ws) {
  Margins& m = ws.margins;
  const double range = options.accelerationRange;
  const Vec3& a = state.platform.acceleration;
  fitAffine(model, state, ws, range, [&](State& s) { s.platform.acceleration.x() += range; });
  m.accelerationForward = along(ws, 1.0, range, a.x());
  m.accelerationBackward = along(ws, -1.0, range, a.x());
  fitAffine(model, state, ws, range, [&](State& s) { s.platform.acceleration.y() += range; });
  m.accelerationLeft = along(ws, 1.0, range, a.y());
  m.accelerationRight = along(ws, -1.0, range, a.y());
}

// Every load is a polynomial of degree two in ω_z (Eqs. 7–11 and 18: ω × v, ω × (ω × r),
// ω × I ω), so two probes at ω_z ± range give TOM_i(ω_z + Δ) = T_i + b_i Δ + c_i Δ² exactly.
void yawRate(const Model& model, const State& state, const MarginOptions& options,
             MarginWorkspace& ws) {
  Margins& m = ws.margins;
  const double range = options.yawRateRange;
  const Vec3& v = state.platform.velocity;
  const double curvature = 1.0 / (2.0 * range * range);
  probe(model, state, ws, [&](State& s) { s.platform.velocity.z() += range; });
  for (std::size_t i = 0; i < ws.tom.size(); ++i) {
    const double plus = ws.probeTom[i], t0 = ws.tom[i];
    ws.polynomial[i] = {t0, plus / (2.0 * range), (plus - t0) * curvature};
  }
  probe(model, state, ws, [&](State& s) { s.platform.velocity.z() -= range; });
  for (std::size_t i = 0; i < ws.tom.size(); ++i) {
    const double minus = ws.probeTom[i], t0 = ws.tom[i];
    ws.polynomial[i].c1 -= minus / (2.0 * range);     // (T+ − T−) / 2h
    ws.polynomial[i].c2 += (minus - t0) * curvature;  // (T+ + T− − 2 T0) / 2h²
  }
  m.yawRateLeft = along(ws, 1.0, range, v.z());
  m.yawRateRight = along(ws, -1.0, range, v.z());

  // The turning radius: the same polynomial about ω_z = 0, at the current speed.
  const double w0 = v.z();
  for (AxisPolynomial& p : ws.polynomial)
    p = {p.c0 - p.c1 * w0 + p.c2 * w0 * w0, p.c1 - 2.0 * p.c2 * w0, p.c2};
  const double speed = std::hypot(v.x(), v.y());
  for (const double sign : {1.0, -1.0}) {
    MarginSet radius = firstCrossings(ws.polynomial, m.thresholds, sign, 0.0, range);
    for (Margin& margin : radius) {
      if (speed == 0.0) margin.status = MarginStatus::Undefined;
      if (margin.status == MarginStatus::Bounded)
        margin.change = margin.value = speed / margin.change;
    }
    (sign > 0.0 ? m.turningRadiusLeft : m.turningRadiusRight) = radius;
  }
}

// Every load is linear in the gravity vector g_M (Eq. 14 enters Eqs. 10–11, 24–28 and 33 as a
// base acceleration), so TOM_i = a_i + B_i · g_M: four probes of non-coplanar gravity fix it.
// Returns |g|.
double fitGravity(const Model& model, const State& state, MarginWorkspace& ws) {
  constexpr double kSlopes[4] = {0.0, kPi / 2, kPi / 2, kPi / 2};
  constexpr double kHeadings[4] = {0.0, 0.0, kPi / 2, kPi};
  Eigen::Matrix4d design;
  for (int k = 0; k < 4; ++k) {
    probe(model, state, ws, [&](State& s) {
      s.slope = kSlopes[k];
      s.heading = kHeadings[k];
    });
    design.row(k) << 1.0, ws.evaluation.gravity.transpose();
    for (std::size_t i = 0; i < ws.tom.size(); ++i) ws.gravityProbe[i][k] = ws.probeTom[i];
  }
  const double gravity = -design(0, 3);  // the flat probe: g_M = (0, 0, −|g|)
  const Eigen::Matrix4d inverse = design.inverse();
  for (std::size_t i = 0; i < ws.tom.size(); ++i) ws.gravityFit[i] = inverse * ws.gravityProbe[i];
  return gravity;
}

// At heading φ the horizontal part of gravity along axis i's sensitivity: with
// g_M = |g| (−sin θ cos φ, sin θ sin φ, −cos θ) (Eq. 14), TOM_i = a_i + |g| (u_i sin θ − B_iz cos
// θ) with u_i = −B_ix cos φ + B_iy sin φ. From a slope θ0 steepened by Δ, TOM_i = a_i + A sin Δ +
// C cos Δ; with s = tan(Δ/2) a crossing is the root of a quadratic in s (weight 1).
AxisPolynomial slopePolynomial(const Eigen::Vector4d& fit, double gravity, double u,
                               double theta0) {
  const double bz = fit[3];
  const double a = gravity * (u * std::cos(theta0) + bz * std::sin(theta0));
  const double c = gravity * (u * std::sin(theta0) - bz * std::cos(theta0));
  return {fit[0] + c, 2.0 * a, fit[0] - c};
}

// s = tan(Δ/2) back to the slope change Δ; value = θ0 + Δ.
MarginSet slopeFromHalfAngle(MarginSet set, double theta0) {
  for (Margin& margin : set) {
    if (margin.status != MarginStatus::Bounded) continue;
    margin.change = 2.0 * std::atan(margin.change);
    margin.value = theta0 + margin.change;
  }
  return set;
}

void slopes(const Model& model, const State& state, MarginWorkspace& ws) {
  Margins& m = ws.margins;
  const double gravity = fitGravity(model, state, ws);
  const std::size_t axes = ws.tom.size();
  const auto sensitivity = [&](std::size_t i, const Vec2& direction) {
    const Eigen::Vector4d& fit = ws.gravityFit[i];
    return -fit[1] * direction.x() + fit[2] * direction.y();
  };

  // At the current heading, from the current slope up to 90°.
  const double theta0 = state.slope;
  for (std::size_t i = 0; i < axes; ++i)
    ws.polynomial[i] = slopePolynomial(
        ws.gravityFit[i], gravity,
        sensitivity(i, Vec2(std::cos(state.heading), std::sin(state.heading))), theta0);
  m.slopeAtHeading = slopeFromHalfAngle(
      firstCrossings(ws.polynomial, m.thresholds, 1.0, 1.0, std::tan((kPi / 2 - theta0) / 2)),
      theta0);

  // The curve, from flat ground (s ≤ tan 45° = 1).
  for (std::size_t k = 0; k < m.slopeHeadings.size(); ++k) {
    for (std::size_t i = 0; i < axes; ++i)
      ws.polynomial[i] =
          slopePolynomial(ws.gravityFit[i], gravity, sensitivity(i, ws.headingDirection[k]), 0.0);
    m.slopeByHeading[k] =
        slopeFromHalfAngle(firstCrossings(ws.polynomial, m.thresholds, 1.0, 1.0, 1.0), 0.0);
  }

  // A larger u_i brings axis i's crossing no later (∂TOM_i/∂u_i = |g| sin θ ≥ 0), so each axis
  // is worst at its largest u_i = |(B_ix, B_iy)|, at heading atan2(B_iy, −B_ix).
  for (std::size_t i = 0; i < axes; ++i) {
    const Eigen::Vector4d& fit = ws.gravityFit[i];
    ws.polynomial[i] = slopePolynomial(fit, gravity, std::hypot(fit[1], fit[2]), 0.0);
  }
  m.worstSlope =
      slopeFromHalfAngle(firstCrossings(ws.polynomial, m.thresholds, 1.0, 1.0, 1.0), 0.0);
  for (int k = 0; k < kMarginThresholdCount; ++k) {
    const int axis = m.worstSlope[k].axis;
    const double heading =
        axis < 0 ? 0.0 : std::atan2(ws.gravityFit[axis][2], -ws.gravityFit[axis][1]);
    const double wrapped = heading < 0.0 ? heading + 2.0 * kPi : heading;
    m.worstHeading[k] = wrapped < 2.0 * kPi ? wrapped : 0.0;  // −1e-17 + 2π rounds to 2π
  }
}

}  // namespace

const char* toString(MarginThreshold threshold) {
  switch (threshold) {
    case MarginThreshold::Avoidance:
      return "avoidance";
    case MarginThreshold::Stop:
      return "stop";
    case MarginThreshold::Tipping:
      return "tipping";
  }
  return "unknown";
}

const char* toString(MarginStatus status) {
  switch (status) {
    case MarginStatus::Bounded:
      return "bounded";
    case MarginStatus::Unbounded:
      return "unbounded";
    case MarginStatus::AlreadyPassed:
      return "already_passed";
    case MarginStatus::Undefined:
      return "undefined";
  }
  return "unknown";
}

MarginWorkspace makeMarginWorkspace(const Model& model, const MarginOptions& options) {
  if (options.headingCount < 1) throw std::invalid_argument("headingCount: must be at least 1");
  const auto axes = static_cast<std::size_t>(model.axisCount());
  const auto headings = static_cast<std::size_t>(options.headingCount);
  MarginWorkspace ws;
  ws.evaluation = makeWorkspace(model);
  ws.probe = makeState(model);
  ws.tom.assign(axes, 0.0);
  ws.probeTom.assign(axes, 0.0);
  ws.polynomial.assign(axes, AxisPolynomial{});
  ws.gravityProbe.assign(axes, Eigen::Vector4d::Zero());
  ws.gravityFit.assign(axes, Eigen::Vector4d::Zero());
  ws.margins.slopeHeadings.resize(headings);
  ws.headingDirection.resize(headings);
  for (std::size_t k = 0; k < headings; ++k) {
    const double heading = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(headings);
    ws.margins.slopeHeadings[k] = heading;
    ws.headingDirection[k] = Vec2(std::cos(heading), std::sin(heading));
  }
  ws.margins.slopeByHeading.assign(headings, MarginSet{});
  ws.margins.otherPayloadMass.assign(static_cast<std::size_t>(model.toolCount() - 1), MarginSet{});
  return ws;
}

const Margins& computeMargins(const Model& model, const Parameters& parameters, const State& state,
                              const MarginOptions& options, MarginWorkspace& ws) {
  if (ws.tom.size() != static_cast<std::size_t>(model.axisCount()) ||
      ws.probe.q.size() != model.jointCount() ||
      ws.margins.otherPayloadMass.size() != static_cast<std::size_t>(model.toolCount() - 1))
    throw std::invalid_argument("margin workspace: made for another model");
  const Eigen::Index joints = model.jointCount();
  if (state.q.size() != joints || state.qd.size() != joints || state.qdd.size() != joints ||
      state.otherPayloads.size() != ws.margins.otherPayloadMass.size() ||
      state.otherToolWrenches.size() != ws.margins.otherPayloadMass.size())
    throw std::invalid_argument("state: sized for another model (see validateState)");
  if (ws.margins.slopeHeadings.size() != static_cast<std::size_t>(options.headingCount))
    throw std::invalid_argument("margin workspace: made for another heading count");
  const Vec3& direction = options.toolForceDirection;
  if (!direction.allFinite() || direction.norm() == 0.0)
    throw std::invalid_argument("toolForceDirection: must be a finite, non-zero vector");

  Margins& m = ws.margins;
  m.thresholds = {parameters.margins.tom2, parameters.margins.tom1, 0.0};
  computeToms(model, state, ws.evaluation);
  ws.tom = ws.evaluation.report.tom;
  m.tomMax = ws.evaluation.report.tomMax;
  m.tomMaxAxis = ws.evaluation.report.tomMaxAxis;

  payloadAndToolForce(model, state, options, ws);
  platformAcceleration(model, state, options, ws);
  yawRate(model, state, options, ws);
  slopes(model, state, ws);
  return m;
}

}  // namespace tipover
