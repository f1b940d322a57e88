// The profiles beside tests/models/small_wmm/small_wmm.urdf override every key; each is checked
// against the hand-computed values of the URDF.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "loader_test_support.hpp"

namespace tipover::loader_test {
namespace {

using test::allNear;

// --- profiles ---

TEST(Profile, OverridesEveryKey) {
  const LoadedRobot robot = load(smallWmm(), testModel("small_wmm/two_joint_arm.profile.json"));
  const Model& model = robot.model;
  EXPECT_EQ(robot.profilePath, testModel("small_wmm/two_joint_arm.profile.json"));
  EXPECT_TRUE(robot.detected.empty()) << robot.detected.front();

  // Two arm joints: joint3 is held at zero, so link3 rides on body 2 and is the tool.
  ASSERT_EQ(model.jointCount(), 2);
  EXPECT_EQ(model.toolLink(), "link3");
  const Vec3 link3Com(0.35, 0.0, 0.0);  // link3 origin (0.3, 0, 0) + 0.05 x, in link2's frame
  EXPECT_NEAR(model.armBodies()[1].mass, 1.7, kTight);
  EXPECT_TRUE(
      allNear(Vec3((1.0 * Vec3(0.15, 0, 0) + 0.2 * Vec3(0.1, 0, 0.05) + 0.5 * link3Com) / 1.7),
              model.armBodies()[1].com, kTight));
  EXPECT_TRUE(allNear(Vec3(0.3, 0.0, 0.0), model.toolInBody().translation, kTight));

  // Wheels named with a radius of 0.12 m; frame M 0.17 m below base_link, yawed 90°.
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, -0.17), model.platformToM().translation, kTight));
  EXPECT_TRUE(allNear(rotZ(kQuarterTurn), model.platformToM().rotation, kTight));
  ASSERT_EQ(model.wheels().size(), 4u);
  std::set<std::pair<double, double>> corners;
  for (const Wheel& wheel : model.wheels()) {
    EXPECT_EQ(wheel.radius, 0.12);
    EXPECT_NEAR(wheel.contact.z(), 0.0, kTight);
    corners.insert(
        {std::round(wheel.contact.x() * 1e9) / 1e9, std::round(wheel.contact.y() * 1e9) / 1e9});
  }
  // A base point (x, y) is (y, −x) in M.
  const std::set<std::pair<double, double>> expected{
      {0.25, -0.2}, {-0.25, -0.2}, {0.25, 0.2}, {-0.25, 0.2}};
  EXPECT_EQ(corners, expected);
  EXPECT_GT(twiceSignedArea(model.polygon()), 0.0);
  EXPECT_TRUE(allNear(Vec3(0.0, -0.1, 0.27), model.originR(), kTight));
  EXPECT_TRUE(allNear(Mat3::Identity(), model.armRootRotation(), kTight));

  // Numbers.
  EXPECT_EQ(model.defaultPayload().mass, 2.5);
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.05), model.defaultPayload().com, 0.0));
  EXPECT_EQ(robot.parameters.margins.tom1, -5.0);
  EXPECT_EQ(robot.parameters.margins.tom2, -300.0);
  EXPECT_TRUE(allNear(std::vector<double>{0.001, 0.002}, robot.parameters.jointGains, 0.0));
  EXPECT_TRUE(allNear(Vec3(0.1, 0.2, 0.3), robot.parameters.platformGains, 0.0));
  EXPECT_TRUE(allNear(Vec3(-0.2, -0.1, -0.5), robot.parameters.platformVelocityMin, 0.0));
  EXPECT_TRUE(allNear(Vec3(0.3, 0.1, 0.5), robot.parameters.platformVelocityMax, 0.0));
  EXPECT_TRUE(allNear(Vec3(0.5, 0.6, 1.5), robot.parameters.platformAccelerationLimit, 0.0));
  EXPECT_TRUE(allNear(Vec3(3.0, 4.0, 8.0), robot.parameters.platformJerkLimit, 0.0));
  EXPECT_EQ(robot.parameters.avoidanceAccelerationLimit, 7.5);
  EXPECT_EQ(model.joints()[0].lowerLimit, -1.0);
  EXPECT_EQ(model.joints()[0].upperLimit, 1.0);
  EXPECT_EQ(model.joints()[1].lowerLimit, -0.5);
  EXPECT_EQ(model.joints()[1].upperLimit, 0.7);
  EXPECT_EQ(model.joints()[0].velocityLimit, 1.5);
  EXPECT_EQ(model.joints()[1].velocityLimit, 1.5);
  EXPECT_EQ(model.joints()[0].effortLimit, 50.0);  // not in the profile: the URDF's
  EXPECT_EQ(robot.parameters.terrain.rollingFriction, 0.03);
  EXPECT_EQ(robot.parameters.terrain.tractionCoefficient, 0.8);
}

TEST(Profile, TriangleSupportPolygonCentresFrameM) {
  const LoadedRobot robot = load(smallWmm(), testModel("small_wmm/triangle.profile.json"));
  const Model& model = robot.model;
  // A triangle's area centroid is the mean of its corners.
  const std::vector<Vec3> corners{{0.3, 0.0, -0.15}, {-0.2, 0.25, -0.15}, {-0.2, -0.25, -0.15}};
  const Vec3 centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
  EXPECT_TRUE(allNear(centroid, model.platformToM().translation, kTight));
  ASSERT_EQ(model.polygon().size(), 3u);
  ASSERT_EQ(model.wheels().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(allNear(Vec2((corners[i] - centroid).head<2>()), model.polygon()[i], kTight));
    EXPECT_EQ(model.wheels()[i].radius, 0.0);
    EXPECT_TRUE(model.wheels()[i].link.empty());
  }
  EXPECT_TRUE(allNear(Vec2::Zero(), model.polygonCentroid(), kTight));
  // Platform, arm, tool and frame M still detected; the wheels not.
  ASSERT_EQ(robot.detected.size(), 4u);
  EXPECT_EQ(robot.detected[0].rfind("platform:", 0), 0u);
  EXPECT_EQ(robot.detected[1].rfind("arm:", 0), 0u);
  EXPECT_EQ(robot.detected[2].rfind("tool:", 0), 0u);
  EXPECT_EQ(robot.detected[3].rfind("frame M:", 0), 0u);
}

TEST(Profile, PentagonKeepsItsOrderAndPerJointValues) {
  const LoadedRobot robot = load(smallWmm(), testModel("small_wmm/pentagon.profile.json"));
  const Model& model = robot.model;
  const std::vector<Vec2> corners{
      {0.3, 0.0}, {0.1, 0.28}, {-0.25, 0.18}, {-0.25, -0.18}, {0.1, -0.28}};
  // Area centroid by a fan of triangles from corner 0: each triangle's centroid weighted by its
  // area.
  double area = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    const Vec2 u = corners[i] - corners[0];
    const Vec2 v = corners[i + 1] - corners[0];
    const double triangle = 0.5 * (u.x() * v.y() - u.y() * v.x());
    area += triangle;
    weighted += triangle * (corners[0] + corners[i] + corners[i + 1]) / 3.0;
  }
  const Vec2 centroid = weighted / area;
  EXPECT_TRUE(
      allNear(Vec3(centroid.x(), centroid.y(), -0.15), model.platformToM().translation, kTight));
  ASSERT_EQ(model.polygon().size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_TRUE(allNear(Vec2(corners[i] - centroid), model.polygon()[i], kTight));
  EXPECT_TRUE(allNear(std::vector<double>{0.002, 0.002, 0.002}, robot.parameters.jointGains, 0.0));
  EXPECT_EQ(model.joints()[0].velocityLimit, 1.0);
  EXPECT_EQ(model.joints()[1].velocityLimit, 2.0);
  EXPECT_EQ(model.joints()[2].velocityLimit, 0.3);
}

TEST(Profile, BesideTheUrdfIsFoundByName) {
  const std::string urdf = testModel("inertia_warnings/inertia_warnings.urdf");
  const LoadedRobot robot = load(urdf);
  EXPECT_EQ(robot.profilePath, testModel("inertia_warnings/inertia_warnings.profile.json"));
  EXPECT_EQ(robot.model.axisCount(), 4);
}

TEST(Profile, ArmRootThatIsThePlatformLeavesItsMassOnThePlatform) {
  TemporaryFolder folder;
  const std::string profile =
      folder.write("plate.profile.json",
                   R"({"support_polygon": [[0.2, 0, 0], [-0.1, 0.2, 0], [-0.1, -0.2, 0]]})");
  const Model& model = load(testModel("bad/no_wheels.urdf"), profile).model;
  EXPECT_EQ(model.platformLink(), "base_link");
  EXPECT_EQ(model.armRootLink(), "base_link");
  EXPECT_EQ(model.armRoot().mass, 0.0);
  EXPECT_NEAR(model.platform().mass, 3.0, kTight);
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.1), model.joints()[0].parentToJoint.translation, kTight));
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.3), model.joints()[1].parentToJoint.translation, kTight));
  EXPECT_EQ(model.toolLink(), "link2");
  EXPECT_EQ(model.armBodies()[1].mass, 0.0);
}
// A joint off the state held at a profile value is the same robot as one whose state has
// that joint at that value (at rest or moving, every other joint free): same mass, COM, TOM
// and joint torques.
TEST(Profile, HeldJointsAreTheStateAtTheirValue) {
  TemporaryFolder folder;
  const std::string common =
      R"("platform_link": "base_link", "tool_link": "link3", "wheels": {"links": ["front_left_wheel",
      "front_right_wheel", "rear_left_wheel", "rear_right_wheel"], "radius": 0.12})";
  const LoadedRobot held =
      load(smallWmm(), folder.write("held.json", "{" + common +
                                                     R"(, "arm_joints": ["joint1", "joint2"],
                                                "held_joints": {"joint3": 0.07}})"));
  const LoadedRobot free =
      load(smallWmm(),
           folder.write("free.json",
                        "{" + common + R"(, "arm_joints": ["joint1", "joint2", "joint3"]})"));
  test::Rng rng(23);
  Workspace heldWs = makeWorkspace(held.model), freeWs = makeWorkspace(free.model);
  for (int trial = 0; trial < 50; ++trial) {
    const State heldState = test::randomMovingState(held.model, rng);
    State freeState = makeState(free.model);
    freeState.q << heldState.q, 0.07;
    freeState.qd << heldState.qd, 0.0;
    freeState.qdd << heldState.qdd, 0.0;
    freeState.platform = heldState.platform;
    freeState.slope = heldState.slope;
    freeState.heading = heldState.heading;
    freeState.payload = heldState.payload;
    freeState.toolWrench = heldState.toolWrench;
    const Report& a = evaluate(held.model, held.parameters, heldState, heldWs);
    const Report& b = evaluate(free.model, free.parameters, freeState, freeWs);
    const double scale = 1e-12 * a.mass * 9.81;
    EXPECT_NEAR(a.mass, b.mass, 1e-12 * a.mass);
    EXPECT_TRUE(allNear(a.com, b.com, 1e-12)) << trial;
    EXPECT_TRUE(allNear(a.tom, b.tom, scale)) << trial;
    EXPECT_NEAR(a.jointTorque[0], b.jointTorque[0], scale) << trial;
    EXPECT_NEAR(a.jointTorque[1], b.jointTorque[1], scale) << trial;
  }
}

TEST(Profile, AHeldJointMustBeOffTheStateAndWithinItsLimits) {
  TemporaryFolder folder;
  const auto errorOf = [&](const std::string& profile) {
    try {
      (void)load(smallWmm(), folder.write("p.json", profile));
    } catch (const ModelError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf(R"({"held_joints": {"joint1": 0.1}})")
                .find("held_joints.joint1: is a state joint: its value is in the state"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"arm_joints": ["joint1"], "held_joints": {"joint3": 0.5}})")
                .find("held_joints.joint3: 0.5 lies outside the joint's limits [0, 0.1]"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"held_joints": {"elbow": 0.5}})").find("held_joints.elbow: no joint named"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"held_joints": {"arm_mount": 0.5}})")
                .find("held_joints.arm_mount: a fixed joint has nothing to hold"),
            std::string::npos);
}

}  // namespace
}  // namespace tipover::loader_test
