// The ground's load zero to rounding, and results that are not finite (issue 12): the ZMP is
// undefined (said so), traction lacking, whatever the sign of the rounding noise; a report or
// a summary holding a non-finite number is refused naming the input, never a verdict.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <limits>
#include <string>

#include "support/paper_robot.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover {
namespace {

using test_support::paperParameters;
using test_support::paperRobot;

// The paper robot at rest with the tool pulled by `force` (tool frame).
Report pulled(const Vec3& force) {
  State state = makeState(paperRobot());
  state.q << 0.26, 1.57, -2.09, 0.0, 0.52, 0.0;
  state.toolWrench.head<3>() = force;
  Workspace ws = makeWorkspace(paperRobot());
  return evaluate(paperRobot(), paperParameters(), state, ws);
}

// The tool force that lifts a fraction `lifted` of the ground's load: the normal force is
// affine in the tool force, so its gradient is read off the unit forces exactly.
Vec3 liftingForce(double lifted) {
  const double n0 = pulled(Vec3::Zero()).normalForce;
  Vec3 gradient;
  for (int k = 0; k < 3; ++k) gradient[k] = pulled(Vec3::Unit(k)).normalForce - n0;
  return -lifted * n0 * gradient / gradient.squaredNorm();
}

std::string zmpVerdict(const Report& report) {
  for (const CriterionVerdict& verdict : criteriaVerdicts(paperRobot(), report))
    if (verdict.criterion == "zmp") return verdict.verdict;
  return "(none)";
}

TEST(UnloadedGround, ZmpIsUndefinedAndTractionLackingWhateverTheNoise) {
  const double weight = pulled(Vec3::Zero()).mass * 9.81;
  for (const double lifted : {1.0 - 1e-12, 1.0 - 1e-14, 1.0, 1.0 + 1e-14, 1.0 + 1e-12}) {
    SCOPED_TRACE(::testing::Message() << "lifted " << std::setprecision(17) << lifted);
    const Report report = pulled(liftingForce(lifted));
    ASSERT_LT(std::abs(report.normalForce), 1e-9 * weight);  // the set-up: zero to rounding
    EXPECT_FALSE(report.zmp.allFinite()) << report.zmp.transpose();
    EXPECT_TRUE(std::isnan(report.zmpMargin));
    EXPECT_FALSE(report.tractionOk);
    EXPECT_EQ(zmpVerdict(report), "undefined: no normal load on the ground");
  }
}

TEST(UnloadedGround, ASmallRealLoadStillHasAZmp) {
  const Report report = pulled(liftingForce(1.0 - 1e-6));
  ASSERT_GT(report.normalForce, 0.0);
  EXPECT_TRUE(report.zmp.allFinite());
  // The ZMP from its definition: the in-plane applied moment about it vanishes.
  const Vec3 about(report.zmp.x(), report.zmp.y(), 0.0);
  const Vec3 moment = report.appliedMoment - about.cross(report.appliedForce);
  EXPECT_LT(moment.head<2>().norm(), 1e-6 * report.appliedMoment.norm());
}

TEST(NonFiniteResults, AreRefusedNamingTheInputAndTheQuantity) {
  Report report = pulled(Vec3::Zero());
  EXPECT_NO_THROW(requireFiniteReport(report, "state.json"));
  report.sigma = std::numeric_limits<double>::quiet_NaN();
  try {
    requireFiniteReport(report, "state.json");
    ADD_FAILURE() << "a NaN sigma passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::OutOfRange);
    EXPECT_EQ(std::string(e.what()).rfind("state.json: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("non-finite sigma"), std::string::npos) << e.what();
  }
  SimulationSummary summary;
  EXPECT_NO_THROW(requireFiniteSummary(summary, "run.json"));
  summary.tomMax = std::numeric_limits<double>::infinity();
  EXPECT_THROW(requireFiniteSummary(summary, "run.json"), InputError);
}

}  // namespace
}  // namespace tipover
