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

}  // namespace
}  // namespace tipover
