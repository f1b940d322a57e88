// The criteria beside TOM (ZMP, force-angle, moment-height, support forces) on a moving,
// turning robot on a slope with a tool wrench, each against an independent truth built from
// the reference's d'Alembert sum over the bodies (support/reference.hpp). At rest the net
// force is the weight, so a wrong force or frame in a criterion hides there: these cases
// load the robot with inertial forces and a tool wrench that the weight alone does not
// have.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/checks.hpp"
#include "support/random_cases.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::test {
namespace {

constexpr int kCases = 200;
// Finite-difference step and tolerance relative to loadScale: as in test_dynamics.cpp, where
// their error bound is derived.
constexpr double kStep = 5e-4;
constexpr double kFiniteDifferenceTolerance = 1e-8;

// A moving case with the reference's truths the criteria are checked against.
struct LoadedCase {
  MovingCase moving;
  Wrench applied;  // gravity, d'Alembert loads and tool wrench about O_M, frame M
  Vec3 com;        // the whole robot's COM, frame M
  const Model& model() const { return moving.model(); }
  const Report& report() const { return moving.report(); }
};

LoadedCase loadedCase(Rng& rng) {
  MovingCase moving = randomMovingCase(rng, kStep);
  const Model& model = moving.model();
  const State& state = moving.state();
  const Wrench applied =
      appliedLoadsAbout(model, state, moving.motions, BodySelection::All, Vec3::Zero());
  const Vec3 com = centerOfMass(bodiesInM(model, state.q, state.payload));
  return {std::move(moving), applied, com};
}

// The ZMP is where the applied moment has no in-plane part: the reference's loads, moved to
// the reported ZMP, have M_x = M_y = 0 there.
TEST(CriteriaMoving, ZmpIsWhereTheAppliedMomentHasNoInPlanePart) {
  forEachRandomCase(7001, kCases, [](Rng& rng) {
    const LoadedCase c = loadedCase(rng);
    const Report& report = c.report();
    if (!(-c.applied.force.z() > 1e-3 * c.moving.scale)) return;  // no normal load: no ZMP
    const Vec3 zmp(report.zmp.x(), report.zmp.y(), 0.0);
    const Wrench atZmp = shiftedTo(c.applied, Vec3::Zero(), zmp);
    const double tolerance = kFiniteDifferenceTolerance * c.moving.scale * (1.0 + zmp.norm());
    EXPECT_NEAR(atZmp.moment.x(), 0.0, tolerance);
    EXPECT_NEAR(atZmp.moment.y(), 0.0, tolerance);
    for (int i = 0; i < c.model().axisCount(); ++i) {
      EXPECT_NEAR(report.zmpDistance[i], signedDistanceToAxis(c.model().polygon(), i, report.zmp),
                  1e-9 * (1.0 + zmp.norm()));
    }
  });
}

// Papadopoulos–Rey written from their paper's definitions, with acos and an explicit sign:
// f_i = (1 − â âᵀ) f_r, n_i = â âᵀ n_r, f*_i = f_i + (l̂_i × n_i) / |l_i|,
// θ_i = σ_i acos(f̂*_i · l̂_i), σ_i = +1 when f*_i passes inside axis i, and β = min θ_i |f_r|,
// with f_r and n_r (about the COM) the reference's net applied force and moment.
double forceAngle(const LoadedCase& c, int axis, const Vec3& netMomentAtCom) {
  const Vec3 a = axisDirection(c.model().polygon(), axis);
  const Vec3 toAxis = axisStart(c.model().polygon(), axis) - c.com;
  const Vec3 lever = toAxis - toAxis.dot(a) * a;
  const Vec3 f = c.applied.force - c.applied.force.dot(a) * a;
  const Vec3 n = netMomentAtCom.dot(a) * a;
  const Vec3 effective = f + lever.normalized().cross(n) / lever.norm();
  const double cosine = std::clamp(effective.normalized().dot(lever.normalized()), -1.0, 1.0);
  // Inside: the effective force, seen along the axis, turns from the lever towards −â.
  const double sign = effective.cross(lever).dot(a) <= 0.0 ? 1.0 : -1.0;
  return sign * std::acos(cosine);
}

TEST(CriteriaMoving, ForceAngleUsesTheNetForceAndMomentAtTheCom) {
  forEachRandomCase(7002, kCases, [](Rng& rng) {
    const LoadedCase c = loadedCase(rng);
    const Report& report = c.report();
    const Vec3 momentAtCom = shiftedTo(c.applied, Vec3::Zero(), c.com).moment;
    // Angles are ratios of loads: their error is the loads' error over the size of the force.
    const double tolerance = kFiniteDifferenceTolerance * c.moving.scale / c.applied.force.norm();
    double measure = std::numeric_limits<double>::infinity();
    for (int i = 0; i < c.model().axisCount(); ++i) {
      const double expected = forceAngle(c, i, momentAtCom);
      EXPECT_NEAR(report.forceAngle[i], expected, tolerance) << "axis " << i;
      measure = std::min(measure, expected * c.applied.force.norm());
    }
    EXPECT_NEAR(report.forceAngleMeasure, measure, tolerance * c.applied.force.norm());
  });
}

// α_i = I_i · (−TOM_i), I_i the platform body's moment of inertia about axis i's line
// (parallel-axis theorem on the reference's platform body), TOM_i from the reference loads.
TEST(CriteriaMoving, MomentHeightUsesThePlatformInertiaAndTheMovingTom) {
  forEachRandomCase(7003, kCases, [](Rng& rng) {
    const LoadedCase c = loadedCase(rng);
    const Report& report = c.report();
    const BodyInM platform =
        bodiesInM(c.model(), c.moving.state().q, c.moving.state().payload).front();
    const std::vector<double> tom = tipOverMoments(c.model().polygon(), c.applied);
    for (int i = 0; i < c.model().axisCount(); ++i) {
      const Vec3 a = axisDirection(c.model().polygon(), i);
      const Vec3 d = platform.com - axisStart(c.model().polygon(), i);
      const double inertia =
          a.dot(platform.inertia * a) + platform.mass * (d - d.dot(a) * a).squaredNorm();
      const double tolerance = kFiniteDifferenceTolerance * c.moving.scale * (1.0 + inertia);
      EXPECT_NEAR(report.momentHeight[i], -inertia * tom[i], tolerance) << "axis " << i;
    }
  });
}

// The support forces balance the applied loads (ΣN = −F_z, Σ y N = −M_x, Σ x N = M_y) and are
// the least-norm such forces, i.e. an affine function a + b x + c y of the contact position.
TEST(CriteriaMoving, SupportForcesBalanceTheMovingLoadsWithLeastNorm) {
  forEachRandomCase(7004, kCases, [](Rng& rng) {
    const LoadedCase c = loadedCase(rng);
    const Report& report = c.report();
    const int n = c.model().axisCount();
    Vec3 sums = Vec3::Zero();  // ΣN, Σ y N, Σ x N
    Eigen::MatrixXd affine(n, 3);
    Eigen::VectorXd forces(n);
    for (int j = 0; j < n; ++j) {
      const Vec2& p = c.model().polygon()[j];
      forces[j] = report.supportForces[j];
      sums += forces[j] * Vec3(1.0, p.y(), p.x());
      affine.row(j) << 1.0, p.x(), p.y();
    }
    const double tolerance = kFiniteDifferenceTolerance * c.moving.scale;
    EXPECT_NEAR(sums[0], -c.applied.force.z(), tolerance);
    EXPECT_NEAR(sums[1], -c.applied.moment.x(), tolerance);
    EXPECT_NEAR(sums[2], c.applied.moment.y(), tolerance);
    const Eigen::VectorXd fit = affine * affine.colPivHouseholderQr().solve(forces);
    EXPECT_TRUE(allNear(fit, forces, tolerance)) << "not least-norm";
  });
}

}  // namespace
}  // namespace tipover::test
