// tiltAboutAxis, the teaching playback's tip illustration: a rigid turn about the chosen
// support axis (points on the axis stay, distances hold, the turn is the angle asked) that
// takes the COM outwards, and leaves the ground and the polygon where they were.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "support/paper_robot.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/scene/tilt.hpp"

namespace tipover::studio {
namespace {

using test_support::loadedPaperRobot;

Scene paperScene() {
  const LoadedRobot& robot = loadedPaperRobot();
  const State state = initialState(robot);
  Workspace ws = makeWorkspace(robot.model);
  evaluate(robot.model, robot.parameters, state, ws);
  computeBodyPoses(robot.model, state, ws);
  return buildScene(robot, robot.parameters, state, ws);
}

TEST(Tilt, IsARigidTurnAboutTheAxisThatTakesTheComOutwards) {
  const Scene before = paperScene();
  ASSERT_EQ(before.polygon.size(), 4U);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& v : before.polygon) centroid += v / 4.0f;
  for (int axis = 0; axis < 4; ++axis) {
    const float angle = 0.3f;
    Scene after = before;
    tiltAboutAxis(after, axis, angle);
    const Eigen::Vector3f a = before.polygon[static_cast<std::size_t>(axis)];
    const Eigen::Vector3f b = before.polygon[static_cast<std::size_t>((axis + 1) % 4)];
    const Eigen::Vector3f o = (b - a).normalized();
    // The COM's offset across the axis turns by the angle, keeping its length.
    const Eigen::Vector3f v0 = (before.com - a) - (before.com - a).dot(o) * o;
    const Eigen::Vector3f v1 = (after.com - a) - (after.com - a).dot(o) * o;
    EXPECT_NEAR(v1.norm(), v0.norm(), 1e-5F);
    EXPECT_NEAR(std::acos(std::clamp(v0.dot(v1) / (v0.norm() * v1.norm()), -1.0f, 1.0f)), angle,
                1e-4F);
    EXPECT_NEAR((after.com - a).dot(o), (before.com - a).dot(o), 1e-5F);
    // Outwards: away from the centroid, across the axis.
    const Eigen::Vector3f out = (a - centroid) - (a - centroid).dot(o) * o;
    EXPECT_GT((after.com - before.com).dot(out), 0.0F) << "axis " << axis;
    // A shape's frame keeps its distance to the axis; the ground and the polygon stay.
    const Eigen::Vector3f p0 = before.shapes.front().transform.block<3, 1>(0, 3);
    const Eigen::Vector3f p1 = after.shapes.front().transform.block<3, 1>(0, 3);
    EXPECT_NEAR((p1 - a).cross(o).norm(), (p0 - a).cross(o).norm(), 1e-5F);
    EXPECT_TRUE(after.ground.isApprox(before.ground));
    for (std::size_t k = 0; k < 4; ++k) EXPECT_TRUE(after.polygon[k].isApprox(before.polygon[k]));
  }
}

TEST(Tilt, ZeroAngleOrAMissingAxisLeavesTheScene) {
  const Scene before = paperScene();
  for (int axis : {0, -1, 4}) {
    Scene after = before;
    tiltAboutAxis(after, axis, axis == 0 ? 0.0f : 0.5f);
    EXPECT_TRUE(after.com.isApprox(before.com));
    EXPECT_TRUE(after.shapes.front().transform.isApprox(before.shapes.front().transform));
  }
}

}  // namespace
}  // namespace tipover::studio
