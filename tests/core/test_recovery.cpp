// The recovery at "stop" (recovery.hpp), checked on the state the issue names: the paper's
// robot with a 20 kg payload on a 15° slope, facing downhill and braking, where TOM_max is past
// TOM_1. The predicted states are re-evaluated independently with evaluate(), and the profile
// is checked against its limits by differences of the states along it.
#include <gtest/gtest.h>

#include <cmath>

#include "support/paper_robot.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/recovery.hpp"

namespace tipover {
namespace {

State stopState(const Model& model) {
  State state = makeState(model);
  state.q << 0.0, 1.5707963267948966, -0.2, 0.0, 0.3, 0.0;
  state.platform.velocity = Vec3(0.3, 0.0, 0.0);
  state.platform.acceleration = Vec3(-1.0, 0.0, 0.0);  // braking
  state.payload = model.defaultPayload();
  state.payload.mass = 20.0;
  state.slope = radians(15.0);
  state.heading = radians(180.0);  // facing downhill
  return state;
}

TEST(Recovery, AtStopItBringsTomMaxBelowTom1AndTheStatesAgreeWithEvaluate) {
  const Model& model = test_support::paperRobot();
  const Parameters parameters = test_support::paperParameters();
  const State state = stopState(model);
  Workspace evaluation = makeWorkspace(model);
  const double tomNow = evaluate(model, parameters, state, evaluation).tomMax;
  ASSERT_GT(tomNow, parameters.margins.tom1) << "the state must be at stop";

  RecoveryWorkspace ws = makeRecoveryWorkspace(model);
  const RecoveryPlan& plan = planRecovery(model, parameters, state, ws);
  ASSERT_TRUE(plan.needed);
  ASSERT_TRUE(plan.reachesSafe);
  EXPECT_LT(plan.tomMax, parameters.margins.tom1);
  EXPECT_LT(plan.tomMax, tomNow);
  EXPECT_GT(plan.time, 0.0);
  EXPECT_LE(plan.time, kRecoveryHorizon);

  // What it predicts at that time is what evaluate() gives for the predicted state.
  State at = makeState(model);
  recoveryStateAt(model, parameters, state, plan, plan.time, at);
  EXPECT_NEAR(evaluate(model, parameters, at, evaluation).tomMax, plan.tomMax,
              1e-9 * std::abs(plan.tomMax));

  // Along it: v_x never reverses, the acceleration stays within max(limit, |braking now|),
  // it changes at most at the jerk limit, v_x is the integral of the acceleration, the joint
  // rates within their limits, v_y, ω_z and the heading unchanged.
  const double h = 1e-3;
  State before = makeState(model), after = makeState(model);
  for (double t = h; t < kRecoveryHorizon; t += h) {
    recoveryStateAt(model, parameters, state, plan, t - h, before);
    recoveryStateAt(model, parameters, state, plan, t, after);
    EXPECT_GE(after.platform.velocity.x(), 0.0) << t;
    EXPECT_LE(std::abs(after.platform.acceleration.x()), 1.0 + 1e-12) << t;
    const double jerk = (after.platform.acceleration.x() - before.platform.acceleration.x()) / h;
    const bool standstill = after.platform.velocity.x() == 0.0;
    const double mean = 0.5 * (before.platform.acceleration.x() + after.platform.acceleration.x());
    if (!standstill) {
      EXPECT_LE(std::abs(jerk), parameters.platformJerkLimit.x() * (1 + 1e-9)) << t;
      EXPECT_NEAR(after.platform.velocity.x() - before.platform.velocity.x(), mean * h, 1e-6) << t;
    }
    for (int i = 0; i < model.jointCount(); ++i)
      EXPECT_LE(std::abs(after.qd[i]), model.joints()[i].velocityLimit * (1 + 1e-12));
    EXPECT_EQ(after.platform.velocity.y(), 0.0);
    EXPECT_EQ(after.platform.velocity.z(), 0.0);
    EXPECT_EQ(after.heading, state.heading);
  }
}

TEST(Recovery, NotNeededAwayFromStop) {
  const Model& model = test_support::paperRobot();
  const Parameters parameters = test_support::paperParameters();
  State state = stopState(model);
  state.slope = 0.0;
  state.platform.acceleration.setZero();
  RecoveryWorkspace ws = makeRecoveryWorkspace(model);
  EXPECT_FALSE(planRecovery(model, parameters, state, ws).needed);
}

}  // namespace
}  // namespace tipover
