#include "tipover/core/paper_cases.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

constexpr double kPi = std::numbers::pi;

// Section V.A, for every case.
constexpr double kDuration = 2.0;     // t ∈ [0, 2] s
constexpr double kTimeStep = 1e-3;    // the 1 ms planning cycle (Section V.B)
constexpr double kPayloadMass = 1.0;  // kg
constexpr double kJointGain = 1e-4;   // k_i
constexpr double kCruiseSpeed = 0.1;  // v_x of cases 2–4, m/s
constexpr double kCase1Rate = 0.04;   // v_x = 0.04 λ t
constexpr double kCase2SlopeDeg = 5.0;

// Case 2's circle in frame R: x = 0.1 + 0.05 sin(πt/2), y = 0.1 − 0.05 cos(πt/2), z = 0.27
// (docs/theory.md: the paper's cos(t/2) read as cos(πt/2)).
ToolPath case2Circle() {
  ToolPath path;
  path.center = Vec3(0.1, 0.1, 0.27);
  path.amplitude = Vec3(0.05, 0.05, 0.0);
  path.angularFrequency = Vec3(kPi / 2, kPi / 2, 0.0);
  path.phase = Vec3(0.0, -kPi / 2, 0.0);  // −cos(a) = sin(a − π/2)
  path.startAtTool = true;
  return path;
}

}  // namespace

Scenario paperCase(const Model& model, const Parameters& parameters, int caseNumber,
                   AvoidanceScheme scheme, double lambda) {
  if (caseNumber < 1 || caseNumber > 4) {
    throw std::invalid_argument("case " + std::to_string(caseNumber) +
                                ": the paper has cases 1 to 4");
  }
  if (model.jointCount() != 6) {
    throw std::invalid_argument("the paper's cases need a six-joint arm (q0 has six values); " +
                                model.name() + " has " + std::to_string(model.jointCount()));
  }
  Scenario scenario;
  scenario.name = "case " + std::to_string(caseNumber) + ", " + toString(scheme);
  scenario.duration = kDuration;

  scenario.initial = makeState(model);
  scenario.initial.q.resize(6);
  scenario.initial.q << kPi / 12, kPi / 2, -2 * kPi / 3, 0.0, kPi / 6, 0.0;
  scenario.initial.payload = model.defaultPayload();
  scenario.initial.payload.mass = kPayloadMass;

  Parameters& run = scenario.parameters;
  run = parameters;
  run.scheme = scheme;
  run.period = kTimeStep;
  // Case 4 changes the platform's ẋ only (Section V.A).
  run.platformStepAxes = PlatformStepAxes::Forward;
  run.margins = TipOverMargins{-10.0, -600.0};
  run.jointGains = std::vector<double>(6, kJointGain);
  run.platformGains = Vec3(0.2, 0.2, 0.6);
  run.terrain.rollingFriction = 0.02;

  VelocitySegment cruise;
  cruise.velocity = Vec3(kCruiseSpeed, 0.0, 0.0);
  switch (caseNumber) {
    case 1: {
      VelocitySegment ramp;
      ramp.acceleration = Vec3(kCase1Rate * lambda, 0.0, 0.0);
      scenario.platform.segments = {ramp};
      scenario.name += ", lambda " + std::to_string(lambda);
      break;
    }
    case 2:
      scenario.platform.segments = {cruise};
      scenario.initial.slope = radians(kCase2SlopeDeg);
      scenario.arm.kind = ArmTaskKind::ToolPath;
      scenario.arm.toolPath = case2Circle();
      break;
    default:
      scenario.platform.segments = {cruise};
      break;
  }
  return scenario;
}

PlatformProfile clampedAtStandstill(const PlatformMotion& motion, double duration) {
  const Vec3& v = motion.velocity;
  const Vec3& a = motion.acceleration;
  // A component that brakes (its acceleration opposing its velocity) stops at −v/a.
  const auto stopsAt = [&](int k) { return v[k] * a[k] < 0.0 ? -v[k] / a[k] : duration; };
  std::vector<double> stops;
  for (int k = 0; k < 3; ++k)
    if (stopsAt(k) < duration) stops.push_back(stopsAt(k));
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  PlatformProfile profile;
  profile.segments.push_back({0.0, v, a});
  for (double stop : stops) {
    const VelocitySegment& last = profile.segments.back();
    VelocitySegment next{stop, last.velocity + last.acceleration * (stop - last.start),
                         last.acceleration};
    for (int k = 0; k < 3; ++k)
      if (stopsAt(k) <= stop) next.velocity[k] = next.acceleration[k] = 0.0;
    profile.segments.push_back(next);
  }
  return profile;
}

Scenario avoidanceScenario(const Model& model, const Parameters& parameters, const State& from,
                           double duration) {
  Scenario scenario;
  scenario.name = std::string("auto-avoid, ") + toString(parameters.scheme);
  scenario.initial = from;
  scenario.initial.qd.setZero(model.jointCount());
  scenario.initial.qdd.setZero(model.jointCount());
  scenario.initial.platform = PlatformMotion{};
  scenario.platform = clampedAtStandstill(from.platform, duration);
  scenario.duration = duration;
  scenario.parameters = parameters;
  // The avoidance changes the speed only: never the heading the user set.
  scenario.parameters.platformStepAxes = PlatformStepAxes::Forward;
  return scenario;
}

const std::array<PaperTable3Row, 3>& paperTable3() {
  static const std::array<PaperTable3Row, 3> rows = {{
      {3, AvoidanceScheme::None, 14.29, -412.98, 14.29, true},
      {3, AvoidanceScheme::ArmAdjustment, 7.22, -420.05, 9.55, true},
      {4, AvoidanceScheme::ArmAndPlatform, 4.39, -422.88, 8.88, true},
  }};
  return rows;
}

}  // namespace tipover
