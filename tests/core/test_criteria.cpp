// The criteria built on the applied loads: ZMP (a second formulation of the TOM), support
// forces (balance, least norm, the lever rule), TOM_opt, ΔTOM and σ, force-angle and
// moment-height at rest in closed form, and Algorithm 1's status on each side of its margins.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "support/checks.hpp"
#include "support/random_cases.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::test {
namespace {

constexpr int kCases = 200;
// Identities and closed forms: double rounding stays below 1e-13 of the magnitudes, any
// modelling error is far above 1e-10 of them.
constexpr double kRelativeTolerance = 1e-10;

std::vector<double> distancesTo(const Model& model, const Vec2& point) {
  std::vector<double> distance;
  for (int i = 0; i < model.axisCount(); ++i) {
    distance.push_back(signedDistanceToAxis(model.polygon(), i, point));
  }
  return distance;
}

// The robot at rest: its mass, COM, gravity in M and weight (N).
struct AtRest {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Vec3 gravity = Vec3::Zero();
};

AtRest atRest(const Model& model, const State& state) {
  const std::vector<BodyInM> bodies = bodiesInM(model, state.q, state.payload);
  return {totalMass(bodies), centerOfMass(bodies), gravityInM(state.slope, state.heading)};
}

State randomStateAtRestOnSlope(const Model& model, Rng& rng) {
  State state = randomStateAtRest(model, rng);
  state.slope = uniform(rng, -0.3, 0.3);
  state.heading = uniform(rng, -std::numbers::pi, std::numbers::pi);
  return state;
}

// Replaces the platform inertia by a uniform box aligned with M and the polygon by the
// rectangle [x0 ± a] × [y0 ± b], one contact per corner.
Model withBoxPlatformOnRectangle(ModelDescription model, const Vec3& boxSize, const Vec2& centre,
                                 const Vec2& halfSize) {
  model.platform.inertiaAboutCom = boxInertia(model.platform.mass, boxSize);
  model.polygon = {centre + Vec2(halfSize.x(), -halfSize.y()), centre + halfSize,
                   centre + Vec2(-halfSize.x(), halfSize.y()), centre - halfSize};
  model.wheels.resize(4);
  for (int j = 0; j < 4; ++j) {
    model.wheels[j].link = "wheel" + std::to_string(j);
    model.wheels[j].radius = 0.0;
    model.wheels[j].contact = Vec3(model.polygon[j].x(), model.polygon[j].y(), 0.0);
  }
  return Model(std::move(model));
}

// The ZMP is where the applied moment has no in-plane part: with N = −F_z,
// zmp = (M_y, −M_x)/N; then TOM_i = −N d_i(zmp) (second formulation of Eq. 30).
TEST(Criteria, ZmpIsASecondFormulationOfTheTom) {
  forEachRandomCase(4001, kCases, [](Rng& rng) {
    const auto [model, state, workspace] = evaluatedCase(rng, randomMovingState);
    const Report& report = workspace.report;

    const double normal = -report.appliedForce.z();
    const double scale = report.appliedMoment.norm() + std::abs(normal);
    EXPECT_NEAR(report.normalForce, normal, kRelativeTolerance * scale) << "normalForce";
    const Vec2 zmp(report.appliedMoment.y() / normal, -report.appliedMoment.x() / normal);
    EXPECT_TRUE(allNear(zmp, report.zmp, kRelativeTolerance * (1.0 + zmp.norm()))) << "zmp";

    const std::vector<double> distance = distancesTo(model, report.zmp);
    EXPECT_TRUE(allNear(distance, report.zmpDistance, kRelativeTolerance * (1.0 + zmp.norm())))
        << "zmpDistance";
    EXPECT_NEAR(report.zmpMargin, *std::min_element(distance.begin(), distance.end()),
                kRelativeTolerance * (1.0 + zmp.norm()));
    std::vector<double> tomFromZmp;
    for (double d : distance) tomFromZmp.push_back(-normal * d);
    EXPECT_TRUE(allNear(tomFromZmp, report.tom, kRelativeTolerance * scale * (1.0 + zmp.norm())))
        << "TOM = -N d(zmp)";
  });
}

// At rest the ZMP is the COM projected along gravity: c_xy − c_z g_xy / g_z, and the normal
// load is M |g_z|.
TEST(Criteria, ZmpAtRestIsTheComProjectedAlongGravity) {
  forEachRandomCase(4002, kCases, [](Rng& rng) {
    const auto [model, state, workspace] = evaluatedCase(rng, randomStateAtRestOnSlope);
    const Report& report = workspace.report;

    const AtRest rest = atRest(model, state);
    const Vec2 zmp = rest.com.head<2>() - rest.com.z() * rest.gravity.head<2>() / rest.gravity.z();
    EXPECT_TRUE(allNear(zmp, report.zmp, kRelativeTolerance * (1.0 + zmp.norm()))) << "zmp";
    EXPECT_NEAR(report.normalForce, -rest.mass * rest.gravity.z(),
                kRelativeTolerance * rest.mass * kGravity);
  });
}

// The support forces of a rigid chassis on equal springs: the least-norm N with Σ N_j = N,
// Σ N_j x_j = M_y, Σ N_j y_j = −M_x. Checked against the balance with the report's applied
// loads in motion and against the tests' own least-norm solve at rest.
TEST(Criteria, SupportForcesBalanceTheAppliedLoadsWithLeastNorm) {
  Rng rng(4003);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    const int contacts = static_cast<int>(model.wheels().size());
    Eigen::MatrixXd balance(3, contacts);
    for (int j = 0; j < contacts; ++j) {
      balance.col(j) << 1.0, model.wheels()[j].contact.x(), model.wheels()[j].contact.y();
    }
    Workspace workspace = makeWorkspace(model);

    // In motion: the balance with the report's own applied loads.
    {
      const Report& report =
          evaluate(model, defaultParameters(model), randomMovingState(model, rng), workspace);
      const Eigen::Vector3d needed(-report.appliedForce.z(), report.appliedMoment.y(),
                                   -report.appliedMoment.x());
      const double scale = needed.norm() + report.appliedMoment.norm();
      ASSERT_EQ(static_cast<int>(report.supportForces.size()), contacts);
      EXPECT_TRUE(allNear(needed, Eigen::Vector3d(balance * toEigen(report.supportForces)),
                          kRelativeTolerance * scale))
          << "[Σ N, Σ N x, Σ N y] in motion";
    }

    // At rest on a slope: the least-norm solution N = Aᵀ (A Aᵀ)⁻¹ [W_n, W_n zmp_x, W_n zmp_y].
    const State state = randomStateAtRestOnSlope(model, rng);
    const Report& report = evaluate(model, defaultParameters(model), state, workspace);
    const AtRest rest = atRest(model, state);
    const double normal = -rest.mass * rest.gravity.z();
    const Vec2 zmp = rest.com.head<2>() - rest.com.z() * rest.gravity.head<2>() / rest.gravity.z();
    const Eigen::Vector3d needed(normal, normal * zmp.x(), normal * zmp.y());
    const Eigen::VectorXd leastNorm =
        balance.transpose() * (balance * balance.transpose()).ldlt().solve(needed);
    EXPECT_TRUE(allNear(leastNorm, toEigen(report.supportForces),
                        kRelativeTolerance * normal * (1.0 + zmp.norm())))
        << "least-norm support forces at rest";
  }
}

// A rectangle [x0 ± a] × [y0 ± b] at rest on flat ground: the lever rule in x and in y,
// N_j = W/4 + W (c_x − x0)(x_j − x0)/(4a²) + W (c_y − y0)(y_j − y0)/(4b²).
TEST(Criteria, RectangleAtRestFollowsTheLeverRule) {
  Rng rng(4004);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Vec2 centre(uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1));
    const Vec2 half(uniform(rng, 0.3, 0.7), uniform(rng, 0.2, 0.5));
    const Model model = withBoxPlatformOnRectangle(randomModel(rng).description(),
                                                   Vec3(1.0, 0.7, 0.3), centre, half);
    const State state = randomStateAtRest(model, rng);
    Workspace workspace = makeWorkspace(model);
    const Report& report = evaluate(model, defaultParameters(model), state, workspace);

    const AtRest rest = atRest(model, state);
    const double weight = rest.mass * kGravity;
    std::vector<double> lever;
    for (const Vec2& corner : model.polygon()) {
      lever.push_back(weight / 4.0 +
                      weight * (rest.com.x() - centre.x()) * (corner.x() - centre.x()) /
                          (4.0 * half.x() * half.x()) +
                      weight * (rest.com.y() - centre.y()) * (corner.y() - centre.y()) /
                          (4.0 * half.y() * half.y()));
    }
    EXPECT_TRUE(allNear(lever, report.supportForces, kRelativeTolerance * weight))
        << "support forces";
  }
}

// Eqs. 34–35 at rest: TOM_opt,i = −N d_i(centroid) with N = M|g_z| and the area centroid,
// ΔTOM = TOM − TOM_opt with TOM in closed form, σ = ½ Σ ΔTOM²; TOM_max and its axis.
TEST(Criteria, TomOptDeltaTomSigmaAndTomMaxAtRest) {
  forEachRandomCase(4005, kCases, [](Rng& rng) {
    const auto [model, state, workspace] = evaluatedCase(rng, randomStateAtRestOnSlope);
    const Report& report = workspace.report;

    const Vec2 centroid = areaCentroid(model.polygon());
    EXPECT_TRUE(allNear(centroid, model.polygonCentroid(), 1e-12)) << "polygonCentroid";
    const AtRest rest = atRest(model, state);
    const double normal = -rest.mass * rest.gravity.z();
    const Wrench gravityAboutOM{rest.mass * rest.gravity, rest.com.cross(rest.mass * rest.gravity)};
    const std::vector<double> tom = tipOverMoments(model.polygon(), gravityAboutOM);
    std::vector<double> tomOpt;
    std::vector<double> deltaTom;
    double sigma = 0.0;
    for (int i = 0; i < model.axisCount(); ++i) {
      tomOpt.push_back(-normal * signedDistanceToAxis(model.polygon(), i, centroid));
      deltaTom.push_back(tom[i] - tomOpt[i]);
      sigma += 0.5 * deltaTom[i] * deltaTom[i];
    }
    const double scale = rest.mass * kGravity * 2.0;
    EXPECT_TRUE(allNear(tomOpt, report.tomOpt, kRelativeTolerance * scale)) << "tomOpt";
    EXPECT_TRUE(allNear(deltaTom, report.deltaTom, kRelativeTolerance * scale)) << "deltaTom";
    EXPECT_NEAR(report.sigma, sigma, kRelativeTolerance * (scale * scale + sigma)) << "sigma";
    const auto largest = std::max_element(tom.begin(), tom.end());
    EXPECT_NEAR(report.tomMax, *largest, kRelativeTolerance * scale) << "tomMax";
    EXPECT_EQ(report.tomMaxAxis, static_cast<int>(largest - tom.begin()));
  });
}

// Force-angle at rest on flat ground: f_r is the weight, θ_i the angle between gravity and
// the perpendicular from the COM to axis i, atan2(d_i, h) (negative past the axis); the
// measure is min θ_i · W.
TEST(Criteria, ForceAngleAtRestOnFlatGround) {
  forEachRandomCase(4006, kCases, [](Rng& rng) {
    const auto [model, state, workspace] = evaluatedCase(rng, randomStateAtRest);
    const Report& report = workspace.report;

    const AtRest rest = atRest(model, state);
    std::vector<double> angle;
    for (double d : distancesTo(model, rest.com.head<2>())) {
      angle.push_back(std::atan2(d, rest.com.z()));
    }
    const double weight = rest.mass * kGravity;
    EXPECT_TRUE(allNear(angle, report.forceAngle, kRelativeTolerance)) << "forceAngle";
    EXPECT_NEAR(report.forceAngleMeasure, *std::min_element(angle.begin(), angle.end()) * weight,
                kRelativeTolerance * weight);
  });
}

// Moment-height at rest on flat ground with a box platform aligned with M: α_i = I_i (−TOM_i),
// TOM_i = −W d_i(COM), I_i = m/12 (o_x²(b² + c²) + o_y²(a² + c²)) + m (d_i(c_p)² + z_p²)
// (parallel axis theorem about axis i); the measure is the smallest α_i.
TEST(Criteria, MomentHeightAtRestWithABoxPlatform) {
  Rng rng(4007);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Vec3 box = Vec3(uniform(rng, 0.6, 1.4), uniform(rng, 0.4, 1.0), uniform(rng, 0.2, 0.5));
    ModelDescription description = randomModel(rng).description();
    description.platform.inertiaAboutCom = boxInertia(description.platform.mass, box);
    const Model model(description);
    const State state = randomStateAtRest(model, rng);
    Workspace workspace = makeWorkspace(model);
    const Report& report = evaluate(model, defaultParameters(model), state, workspace);

    const AtRest rest = atRest(model, state);
    const double weight = rest.mass * kGravity;
    const double m = model.platform().mass;
    const Vec3 cp = model.platform().com;
    const Vec3 s = box.cwiseAbs2();
    std::vector<double> alpha;
    for (int i = 0; i < model.axisCount(); ++i) {
      const Vec3 o = axisDirection(model.polygon(), i);
      const double dp = signedDistanceToAxis(model.polygon(), i, cp.head<2>());
      const double inertia =
          m / 12.0 * (o.x() * o.x() * (s.y() + s.z()) + o.y() * o.y() * (s.x() + s.z())) +
          m * (dp * dp + cp.z() * cp.z());
      const double tom = -weight * signedDistanceToAxis(model.polygon(), i, rest.com.head<2>());
      alpha.push_back(-inertia * tom);
    }
    const double scale = 1.0 + toEigen(alpha).cwiseAbs().maxCoeff();
    EXPECT_TRUE(allNear(alpha, report.momentHeight, kRelativeTolerance * scale)) << "momentHeight";
    EXPECT_NEAR(report.momentHeightMeasure, *std::min_element(alpha.begin(), alpha.end()),
                kRelativeTolerance * scale);
  }
}

// Algorithm 1: Stop past TOM_1, Avoiding for TOM_2 ≤ TOM_max ≤ TOM_1, Safe below TOM_2. At rest
// on flat ground TOM_max = max_i(−W d_i); the margins are put just on either side of it.
TEST(Criteria, StatusOnEachSideOfTheMargins) {
  Rng rng(4008);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    Parameters parameters = defaultParameters(model);
    const State state = randomStateAtRest(model, rng);
    const AtRest rest = atRest(model, state);
    double tomMax = -std::numeric_limits<double>::infinity();
    for (double d : distancesTo(model, rest.com.head<2>())) {
      tomMax = std::max(tomMax, -rest.mass * kGravity * d);
    }
    const double gap = 1e-6 * (1.0 + std::abs(tomMax));

    struct Expected {
      double tom1;
      double tom2;
      TipOverStatus status;
      StatusReason reason;
    };
    const Expected cases[] = {
        {tomMax - gap, tomMax - 2 * gap, TipOverStatus::Stop, StatusReason::PastTom1},
        {tomMax + gap, tomMax - gap, TipOverStatus::Avoiding, StatusReason::InsideTriggerBand},
        {tomMax + 2 * gap, tomMax + gap, TipOverStatus::Safe, StatusReason::MarginAboveTom2},
    };
    for (const Expected& expected : cases) {
      parameters.margins = {expected.tom1, expected.tom2};  // the model stays as it is
      Workspace workspace = makeWorkspace(model);
      const Report& report = evaluate(model, parameters, state, workspace);
      EXPECT_TRUE(report.tractionOk);
      EXPECT_EQ(report.status, expected.status)
          << "TOM_max " << tomMax << ", TOM_1 " << expected.tom1 << ", TOM_2 " << expected.tom2
          << ": got " << toString(report.status);
      EXPECT_EQ(report.reason, expected.reason) << "got " << toString(report.reason);
    }
  }
}

// Algorithm 1, step 3: at rest on a slope the ground must hold M g sinθ with at most
// μ_t M g cosθ. With tanθ ≥ 5 μ_t traction is lacking and the status is Stop whatever the
// TOM; with tanθ ≤ 0.05 and μ_t = 0.6 it is not.
TEST(Criteria, StopWhenTheGroundCannotHoldTheRobot) {
  Rng rng(4009);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    Parameters parameters = defaultParameters(model);
    parameters.margins = {1e9, 1e8};  // every TOM far below TOM_2
    State state = randomStateAtRest(model, rng);
    state.heading = uniform(rng, -std::numbers::pi, std::numbers::pi);

    parameters.terrain.tractionCoefficient = 0.1;
    state.slope = (c % 2 == 0 ? 1.0 : -1.0) * uniform(rng, std::atan(0.5), 0.8);
    Workspace workspace = makeWorkspace(model);
    const Report& steep = evaluate(model, parameters, state, workspace);
    EXPECT_FALSE(steep.tractionOk) << "slope " << state.slope;
    EXPECT_EQ(steep.status, TipOverStatus::Stop) << "got " << toString(steep.status);
    EXPECT_EQ(steep.reason, StatusReason::TractionLacking) << "got " << toString(steep.reason);

    parameters.terrain.tractionCoefficient = 0.6;
    state.slope = uniform(rng, -0.05, 0.05);
    const Report& gentle = evaluate(model, parameters, state, workspace);
    EXPECT_TRUE(gentle.tractionOk) << "slope " << state.slope;
    EXPECT_EQ(gentle.status, TipOverStatus::Safe) << "got " << toString(gentle.status);
    EXPECT_EQ(gentle.reason, StatusReason::MarginAboveTom2) << "got " << toString(gentle.reason);
  }
}

}  // namespace
}  // namespace tipover::test
