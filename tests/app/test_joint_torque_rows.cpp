// The joint-torque rows: each state joint's τ against the URDF's effort limit (the dual-arm
// robot's limits read off its URDF by hand).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tipover/app/joint_torques.hpp"
#include "tipover/loader/loader.hpp"

using namespace tipover;

namespace {

int jointIndex(const Model& model, const std::string& name) {
  const auto& joints = model.joints();
  const auto it = std::find_if(joints.begin(), joints.end(),
                               [&](const ArmJoint& joint) { return joint.name == name; });
  return it == joints.end() ? -1 : static_cast<int>(it - joints.begin());
}

}  // namespace

TEST(JointTorqueRows, RatioToTheUrdfsEffortLimitInTheJointsUnit) {
  const LoadedRobot robot = loadRobot({TIPOVER_TEST_MODELS_DIR "/trees/dual_arm.urdf", "", {}, {}});
  const Model& model = robot.model;
  const int torso = jointIndex(model, "torso_lift_joint");            // prismatic, effort 800 N
  const int shoulder = jointIndex(model, "left_shoulder_pan_joint");  // revolute, 60 N·m
  ASSERT_GE(torso, 0);
  ASSERT_GE(shoulder, 0);
  Report report;
  report.jointTorque.assign(static_cast<std::size_t>(model.jointCount()), 0.0);
  report.jointTorque[static_cast<std::size_t>(torso)] = -400.0;
  report.jointTorque[static_cast<std::size_t>(shoulder)] = 90.0;

  const std::vector<JointTorqueRow> rows = jointTorqueRows(model, report);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(model.jointCount()));
  const JointTorqueRow& t = rows[static_cast<std::size_t>(torso)];
  EXPECT_EQ(t.joint, "torso_lift_joint");
  EXPECT_DOUBLE_EQ(t.ratio, 0.5);
  EXPECT_FALSE(t.overLimit);
  EXPECT_EQ(t.torqueText, "-400 N");
  EXPECT_EQ(t.limitText, "800 N");
  EXPECT_EQ(t.ratioText, "50.0 %");
  const JointTorqueRow& s = rows[static_cast<std::size_t>(shoulder)];
  EXPECT_DOUBLE_EQ(s.ratio, 1.5);
  EXPECT_TRUE(s.overLimit);
  EXPECT_EQ(s.torqueText, "90.0 N·m");
  EXPECT_EQ(s.limitText, "60.0 N·m");
  EXPECT_EQ(s.ratioText, "150 %");
}
