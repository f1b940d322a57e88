// The verified plan (docs/theory.md, "The verified plan"): what a suggestion predicts is what
// re-evaluating its state one period on gives, and it is never worse than doing nothing.
#include <gtest/gtest.h>

#include "support/paper_robot.hpp"
#include "support/plan_checks.hpp"
#include "support/random_model.hpp"
#include "tipover/core/avoidance.hpp"

namespace tipover {
namespace {

TEST(AvoidancePlan, PaperRobotPredictionsHoldAndAreNeverWorseThanNothing) {
  test::Rng rng(9);
  test::checkPlans(test_support::paperRobot(), test_support::paperParameters(), rng);
}

TEST(AvoidancePlan, RandomRobotsPredictionsHoldAndAreNeverWorseThanNothing) {
  test::Rng rng(90);
  for (int m = 0; m < 3; ++m) {
    const Model model = test::randomModel(rng);
    test::checkPlans(model, defaultParameters(model), rng);
  }
}

// The rung a search accepted: 2 the whole step, a scale for the reshaped step, 0 none.
double acceptedRung(const Suggestion& s) {
  return s.stepScale == 0.0 ? 0.0 : (s.reshaped ? s.stepScale : kWholeStepFirst);
}

// The warm start (docs/theory.md, "The verified plan") against the one-off suggestion's search
// from the top: started at or above the rung the cold search accepts, it accepts that rung and
// plans the same state; started below it, it accepts a rung no higher than its start, and its
// plan is still never worse than doing nothing.
TEST(AvoidancePlan, AWarmStartAcceptsTheColdSearchsRungWhenItStartsAtOrAboveIt) {
  const Model& model = test_support::paperRobot();
  const Parameters base = test_support::paperParameters();
  test::Rng rng(95);
  AvoidanceWorkspace cold = makeAvoidanceWorkspace(model);
  AvoidanceWorkspace warm = makeAvoidanceWorkspace(model);
  Workspace fresh = makeWorkspace(model);
  int below = 0, reshapedRungs = 0;
  for (int n = 0; n < 200; ++n) {
    const State state = test::randomMovingState(model, rng);
    Parameters parameters = test::inBand(base, evaluate(model, base, state, fresh).tomMax);
    parameters.scheme = AvoidanceScheme::ArmAndPlatform;
    parameters.horizon = n % 2 == 0 ? 0.0 : 0.05;
    const Suggestion& c = suggestAvoidance(model, parameters, state, cold);
    ASSERT_EQ(c.action, AvoidanceAction::AdjustArmAndPlatform) << n;
    const double coldRung = acceptedRung(c);
    reshapedRungs += c.reshaped;
    for (double start = 1.0; start >= 0x1p-11; start /= 2.0) {
      warm.searchStart = start;
      const Suggestion& w = suggestAvoidance(model, parameters, state, warm);
      if (coldRung <= start) {
        EXPECT_EQ(acceptedRung(w), coldRung) << n << " from " << start;
        EXPECT_EQ(warm.next.q, cold.next.q) << n << " from " << start;
        EXPECT_EQ(warm.next.platform.velocity, cold.next.platform.velocity) << n;
        EXPECT_EQ(w.expectedTomMax, c.expectedTomMax) << n << " from " << start;
      } else {
        ++below;
        EXPECT_LE(acceptedRung(w), start) << n;
        EXPECT_LE(w.expectedTomMax, w.withoutTomMax) << n << " from " << start;
        EXPECT_LE(w.expectedSigma, std::max(w.sigma, w.withoutSigma)) << n;
      }
    }
  }
  // Both branches are exercised: reshaped rungs, and starts below the rung the cold search takes.
  EXPECT_GT(reshapedRungs, 10);
  EXPECT_GT(below, 10);
}

// A closed loop's next start is one rung above the one accepted.
TEST(AvoidancePlan, TheNextSearchStartsOneRungAboveTheAcceptedOne) {
  Suggestion s;
  s.stepScale = 0.25;
  s.reshaped = true;
  EXPECT_EQ(nextSearchStart(s), 0.5);
  s.stepScale = 1.0;
  EXPECT_EQ(nextSearchStart(s), kWholeStepFirst);
  s.reshaped = false;
  EXPECT_EQ(nextSearchStart(s), kWholeStepFirst);
  s.stepScale = 0.0;
  EXPECT_EQ(nextSearchStart(s), kWholeStepFirst);
}

}  // namespace
}  // namespace tipover
