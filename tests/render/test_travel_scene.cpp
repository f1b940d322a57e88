// addTravel and addGhost, the teaching playback's travel on the 3D scene: the grid scrolls by
// the pose shown, the trail runs on the ground from the path's start to the robot (relative to
// the pose shown, so its last point is O_M), and the other run's robot is the same shapes moved
// by the offset, in one translucent colour, inside the scene's widened bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "support/paper_robot.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/scene/scene.hpp"

namespace tipover::studio {
namespace {

using test_support::loadedPaperRobot;

Scene paperScene(double slope) {
  const LoadedRobot& robot = loadedPaperRobot();
  State state = initialState(robot);
  state.slope = slope;
  Workspace ws = makeWorkspace(robot.model);
  evaluate(robot.model, robot.parameters, state, ws);
  computeBodyPoses(robot.model, state, ws);
  return buildScene(robot, robot.parameters, state, ws);
}

// A point of W on the ground plane S (frame S coordinates, z_S = 0).
Eigen::Vector3f inGroundFrame(const Scene& scene, const Eigen::Vector3f& world) {
  return scene.ground.topLeftCorner<3, 3>().transpose() *
         (world - scene.ground.topRightCorner<3, 1>());
}

TEST(TravelScene, TheTrailRunsOnTheGroundFromTheStartToTheRobot) {
  Scene scene = paperScene(0.2);
  // A quarter circle of radius 1 m, 101 poses.
  std::vector<Eigen::Vector2f> path;
  for (int k = 0; k <= 100; ++k) {
    const float a = 0.5f * 3.14159265f * static_cast<float>(k) / 100.0f;
    path.emplace_back(std::sin(a), 1.0f - std::cos(a));
  }
  addTravel(scene, path, 60);
  EXPECT_FLOAT_EQ(scene.groundScroll.x(), path[60].x());
  EXPECT_FLOAT_EQ(scene.groundScroll.y(), path[60].y());
  ASSERT_FALSE(scene.trail.empty());
  const Eigen::Vector3f start = inGroundFrame(scene, scene.trail.front().from);
  const Eigen::Vector3f end = inGroundFrame(scene, scene.trail.back().to);
  EXPECT_NEAR(start.x(), path[0].x() - path[60].x(), 1e-5f);
  EXPECT_NEAR(start.y(), path[0].y() - path[60].y(), 1e-5f);
  EXPECT_NEAR(end.head<2>().norm(), 0.0f, 1e-5f);
  for (const SceneLine& line : scene.trail) {
    // Every point 1 m from the circle's centre, just above the tilted ground.
    for (const Eigen::Vector3f& p : {line.from, line.to}) {
      const Eigen::Vector3f s = inGroundFrame(scene, p);
      EXPECT_NEAR((s.head<2>() + path[60] - Eigen::Vector2f(0.0f, 1.0f)).norm(), 1.0f, 1e-4f);
      EXPECT_NEAR(s.z(), 0.003f, 1e-5f);
    }
  }
}

TEST(TravelScene, NoTrailForAnInstantOutsideThePath) {
  Scene scene = paperScene(0.0);
  addTravel(scene, {{0.0f, 0.0f}, {0.1f, 0.0f}}, 2);
  EXPECT_TRUE(scene.trail.empty());
  EXPECT_EQ(scene.groundScroll, Eigen::Vector2f::Zero());
}

TEST(TravelScene, TheGhostIsTheOtherRobotMovedAndTranslucentInsideTheBounds) {
  Scene scene = paperScene(0.1);
  const Scene other = paperScene(0.1);
  const Eigen::Vector2f offset(0.3f, -0.9f);
  addGhost(scene, other, offset, "without avoidance");
  ASSERT_TRUE(scene.ghost.has_value());
  ASSERT_EQ(scene.ghost->shapes.size(), other.shapes.size());
  const Eigen::Vector3f shift =
      scene.ground.topLeftCorner<3, 3>() * Eigen::Vector3f(offset.x(), offset.y(), 0.0f);
  for (std::size_t i = 0; i < other.shapes.size(); ++i) {
    const Eigen::Matrix4f& moved = scene.ghost->shapes[i].transform;
    const Eigen::Matrix3f turn = moved.topLeftCorner<3, 3>();
    EXPECT_TRUE(turn.isApprox(other.shapes[i].transform.topLeftCorner<3, 3>()));
    EXPECT_TRUE((moved.topRightCorner<3, 1>() - other.shapes[i].transform.topRightCorner<3, 1>())
                    .isApprox(shift, 1e-5f));
    EXPECT_LT(scene.ghost->shapes[i].color[3], 1.0f);
  }
  EXPECT_EQ(scene.ghost->lines.size(), other.polygon.size());
  EXPECT_EQ(scene.ghost->label.text, "without avoidance");
  // Both robots' spheres inside the widened bounds.
  const Eigen::Vector3f moved = other.boundsCenter + shift;
  for (const Eigen::Vector3f& centre : {other.boundsCenter, moved})
    EXPECT_LE((centre - scene.boundsCenter).norm() + other.boundsRadius,
              scene.boundsRadius + 1e-4f);
}

}  // namespace
}  // namespace tipover::studio
