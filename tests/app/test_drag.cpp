// dragStep: the damped-least-squares step of a 3D drag. Forward kinematics (computeBodyPoses,
// through dragPoint) is the independent truth: a small step lands the grabbed point on the
// target; the paper robot's forearm dragged down turns the elbow more than the roll; the
// joints past the link do not move; the limits hold.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/paper_robot.hpp"
#include "tipover/app/drag.hpp"
#include "tipover/app/robot.hpp"

namespace tipover {
namespace {

using test_support::loadedPaperRobot;
using test_support::paperRobot;

constexpr int kForearm = 4;           // arm_link_4, the child of joint_4 (tree joint 3)
const std::vector<bool> kEveryJoint;  // Parameters::ikJoints empty: the drag may move any joint

// The arm half stretched: the elbow (joint_3) at −60°, within its ±120° limits. (At q0 the
// elbow sits at its lower limit, −120°, so a drag down cannot use it; see the next test.)
State halfStretched() {
  State state = initialState(loadedPaperRobot());
  state.q << 0.26, 1.05, -1.05, 0.0, 0.52, 0.0;
  return state;
}

TEST(Drag, TheForearmDraggedDownTurnsTheElbowMoreThanTheRoll) {
  const Model& model = paperRobot();
  ASSERT_EQ(model.joints()[3].name, "joint_4");
  const State state = halfStretched();
  DragWorkspace ws(model);
  // Two points on the forearm's surface (radius 0.06 m about its axis, z of its link frame).
  for (const Vec3& grabbed : {Vec3(0.06, 0.0, 0.2), Vec3(0.0, 0.06, 0.2)}) {
    const Vec3 start = dragPoint(model, state, kForearm, grabbed, ws);
    const Vec3 target = start - Vec3(0.0, 0.0, 0.05);
    const Eigen::VectorXd dq =
        dragStep(model, state, kForearm, grabbed, target, 0.05, kEveryJoint, ws);
    EXPECT_GT(std::abs(dq[2]), std::abs(dq[3])) << dq.transpose();
    EXPECT_GT(std::abs(dq[2]), 1e-3) << dq.transpose();
    EXPECT_EQ(dq[4], 0.0);  // the wrist is past the forearm
    EXPECT_EQ(dq[5], 0.0);
    State moved = state;
    moved.q += dq;
    const Vec3 reached = dragPoint(model, moved, kForearm, grabbed, ws);
    EXPECT_LT((reached - target).norm(), (start - target).norm());
    EXPECT_LT(reached.z(), start.z() - 0.02);
  }
}

// At q0 the elbow is at its limit: the step holds it there and the point still moves down,
// by the shoulder and the roll.
TEST(Drag, AtQ0TheElbowIsAtItsLimitAndStaysThere) {
  const Model& model = paperRobot();
  const State state = initialState(loadedPaperRobot());
  ASSERT_DOUBLE_EQ(state.q[2], model.joints()[2].lowerLimit);
  DragWorkspace ws(model);
  const Vec3 grabbed(0.06, 0.0, 0.2);
  const Vec3 start = dragPoint(model, state, kForearm, grabbed, ws);
  const Eigen::VectorXd dq =
      dragStep(model, state, kForearm, grabbed, start - Vec3(0, 0, 0.05), 0.05, kEveryJoint, ws);
  EXPECT_EQ(dq[2], 0.0);
  State moved = state;
  moved.q += dq;
  EXPECT_LT(dragPoint(model, moved, kForearm, grabbed, ws).z(), start.z());
}

// Undamped and small: the step solves the linearized problem exactly, so forward kinematics
// misses the target by a second-order error: under 1 % of the offset, and a quarter of it
// (within 0.3) when the offset is halved.
TEST(Drag, ASmallUndampedStepReachesTheTargetByForwardKinematics) {
  const Model& model = paperRobot();
  const State state = halfStretched();
  DragWorkspace ws(model);
  const Vec3 grabbed(0.03, -0.02, 0.25);
  const Vec3 start = dragPoint(model, state, kForearm, grabbed, ws);
  const auto miss = [&](const Vec3& offset) {
    const Eigen::VectorXd dq =
        dragStep(model, state, kForearm, grabbed, start + offset, 1e-9, kEveryJoint, ws);
    State moved = state;
    moved.q += dq;
    return (dragPoint(model, moved, kForearm, grabbed, ws) - (start + offset)).norm();
  };
  for (const Vec3& direction :
       {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1), Vec3(-0.6, 0.5, 0.7).normalized()}) {
    const double h = 1e-4;
    const double error = miss(h * direction), halved = miss(0.5 * h * direction);
    EXPECT_LT(error, 0.01 * h) << direction.transpose();
    EXPECT_LT(halved, 0.3 * error) << direction.transpose();
  }
}

TEST(Drag, TheStepKeepsEveryJointWithinItsLimits) {
  const Model& model = paperRobot();
  State state = initialState(loadedPaperRobot());
  state.q[2] = model.joints()[2].lowerLimit;  // the elbow at its limit
  DragWorkspace ws(model);
  const Vec3 grabbed(0.0, 0.0, 0.2);
  const Vec3 start = dragPoint(model, state, kForearm, grabbed, ws);
  for (const Vec3& offset :
       {Vec3(0.3, 0, 0), Vec3(0, 0, 0.3), Vec3(0, 0, -0.3), Vec3(-0.3, 0.2, 0)}) {
    const Eigen::VectorXd dq =
        dragStep(model, state, kForearm, grabbed, start + offset, 0.05, kEveryJoint, ws);
    for (int i = 0; i < model.jointCount(); ++i) {
      const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
      EXPECT_GE(state.q[i] + dq[i], joint.lowerLimit - 1e-12) << i;
      EXPECT_LE(state.q[i] + dq[i], joint.upperLimit + 1e-12) << i;
    }
  }
}

TEST(Drag, ABodyThatIsNoArmLinkIsRefused) {
  const Model& model = paperRobot();
  const State state = initialState(loadedPaperRobot());
  DragWorkspace ws(model);
  EXPECT_THROW((void)dragStep(model, state, 0, Vec3::Zero(), Vec3::Zero(), 0.05, kEveryJoint, ws),
               std::invalid_argument);
  EXPECT_THROW((void)dragPoint(model, state, model.treeJointCount() + 1, Vec3::Zero(), ws),
               std::invalid_argument);
}

}  // namespace
}  // namespace tipover
