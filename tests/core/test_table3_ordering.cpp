// Table 3's ordering of the schemes (Section V.A), asserted on our runs rather than pinned:
// the avoidance must do what the paper's table shows, scheme 3 ahead of scheme 2 ahead of
// scheme 1, read at the end of the run (the reading the paper's TOM_max column needs, see
// docs/theory.md, "Table 3"). The truth compared against is scheme 1 itself: the arm held at
// q0 at constant speed, a constant state.
#include <gtest/gtest.h>

#include <algorithm>

#include "support/paper_robot.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {
namespace {

Simulation run(int caseNumber, AvoidanceScheme scheme) {
  const Model& model = test_support::paperRobot();
  return simulate(model, paperCase(model, test_support::paperParameters(), caseNumber, scheme));
}

TEST(Table3Ordering, EndOfRunValuesAreTheLastSample) {
  const Simulation held = run(3, AvoidanceScheme::ArmAdjustment);
  const SimulationHistory& h = held.history;
  const int last = h.samples() - 1;
  EXPECT_EQ(held.summary.finalTomMax, h.tomMax.back());
  EXPECT_EQ(held.summary.finalSqrtSigma, h.sqrtSigma.back());
  EXPECT_EQ(held.summary.finalMaxAbsDeltaTom, h.deltaTom.col(last).cwiseAbs().maxCoeff());
  // √σ = sqrt(½ Σ ΔTOM_i²) (Eq. 35) at that sample, from the recorded ΔTOM.
  EXPECT_NEAR(held.summary.finalSqrtSigma, std::sqrt(0.5 * h.deltaTom.col(last).squaredNorm()),
              1e-9);
}

TEST(Table3Ordering, AtTheEndOfTheRunScheme3IsAheadOfScheme2IsAheadOfScheme1) {
  const SimulationSummary one = run(3, AvoidanceScheme::None).summary;
  const SimulationSummary two = run(3, AvoidanceScheme::ArmAdjustment).summary;
  const SimulationSummary three = run(4, AvoidanceScheme::ArmAndPlatform).summary;
  EXPECT_LT(three.finalMaxAbsDeltaTom, two.finalMaxAbsDeltaTom);
  EXPECT_LT(two.finalMaxAbsDeltaTom, one.finalMaxAbsDeltaTom);
  EXPECT_LT(three.finalSqrtSigma, two.finalSqrtSigma);
  EXPECT_LT(two.finalSqrtSigma, one.finalSqrtSigma);
  EXPECT_LT(three.finalTomMax, two.finalTomMax);
  EXPECT_LT(two.finalTomMax, one.finalTomMax);
  // Scheme 1 is a constant state: its end is its run maximum.
  EXPECT_NEAR(one.finalTomMax, one.tomMax, 1e-9);
  // Over the run, neither avoidance raises TOM_max above holding the arm (issue 9).
  EXPECT_LE(two.tomMax, one.tomMax);
  EXPECT_LE(three.tomMax, one.tomMax);
  EXPECT_TRUE(one.stable && two.stable && three.stable);
}

// The simulator shapes the avoidance's joint acceleration against the run without avoidance
// (docs/theory.md, "The verified plan"): at every instant TOM_max is no higher than scheme 1's
// at the same instant, the start-up's d'Alembert loads included.
TEST(Table3Ordering, NoInstantOfTheAvoidedRunsIsWorseThanHoldingTheArm) {
  const SimulationHistory one = run(3, AvoidanceScheme::None).history;
  for (const auto& [caseNumber, scheme] : {std::pair{3, AvoidanceScheme::ArmAdjustment},
                                           std::pair{4, AvoidanceScheme::ArmAndPlatform}}) {
    const SimulationHistory avoided = run(caseNumber, scheme).history;
    ASSERT_EQ(avoided.samples(), one.samples());
    for (int k = 0; k < one.samples(); ++k) {
      const auto s = static_cast<std::size_t>(k);
      ASSERT_LE(avoided.tomMax[s], one.tomMax[s]) << toString(scheme) << " at t = " << one.time[s];
    }
    // And the arm moved: the bound did not simply freeze it.
    EXPECT_GT((avoided.q.col(one.samples() - 1) - one.q.col(0)).norm(), 1e-3) << toString(scheme);
  }
}

}  // namespace
}  // namespace tipover
