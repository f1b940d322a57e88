// The hot path allocates nothing once the workspace is made: every heap allocation made
// while evaluate() runs is counted (support/allocation_counter.hpp).
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "support/paper_robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

TEST(NoAllocation, EvaluateOnThePaperRobotAllocatesNothing) {
  if (!test_support::allocationCountingAvailable())
    GTEST_SKIP() << "allocation counting needs glibc and no AddressSanitizer";
  const Model& model = test_support::paperRobot();
  State state = makeState(model);
  state.q << 0.26, 1.57, -2.0, 0.1, 0.5, 0.2;
  state.qd.setConstant(0.5);
  state.qdd.setConstant(-1.0);
  state.platform.velocity << 0.2, 0.05, 0.3;
  state.platform.acceleration << 0.1, -0.1, 0.2;
  state.slope = 0.1;
  state.heading = 0.4;
  state.toolWrench << 5, -3, 2, 0.1, 0.2, -0.3;
  const Parameters& parameters = test_support::paperParameters();
  Workspace workspace = makeWorkspace(model);

  const test_support::AllocationCount allocations;
  for (int k = 0; k < 100; ++k) {
    state.q[0] = 0.26 + 0.001 * k;
    evaluate(model, parameters, state, workspace);
    computeBodyPoses(model, state, workspace);
  }
  EXPECT_EQ(allocations.count(), 0);
  // The counter is live: making a workspace does allocate.
  const Workspace another = makeWorkspace(model);
  EXPECT_GT(allocations.count(), 0);
}

}  // namespace
}  // namespace tipover
