// reachHeight: the tool put at a height, from the start when a vertical descent from it
// succeeds, else from the documented shoulder/elbow seeds (docs/map-spec.md).
#include <gtest/gtest.h>

#include <numbers>

#include "support/paper_robot.hpp"
#include "tipover/core/position_ik.hpp"

using namespace tipover;

namespace {

// The paper robot's q0 (models/paper-wmm/states/q0-rest.json): tool about 0.6 m above O_R.
Eigen::VectorXd q0() {
  constexpr double deg = std::numbers::pi / 180.0;
  return (Eigen::VectorXd(6) << 15, 90, -120, 0, 30, 0).finished() * deg;
}

}  // namespace

TEST(ReachHeight, SeedsVaryOnlyTheShoulderAndElbowWithinTheirLimits) {
  const Model& model = test_support::paperRobot();
  const std::vector<Eigen::VectorXd> seeds = heightSeeds(model, q0());
  ASSERT_EQ(seeds.size(), 9U);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    for (int i = 0; i < model.jointCount(); ++i) {
      const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
      EXPECT_GE(seeds[s][i], joint.lowerLimit) << "seed " << s << " joint " << i;
      EXPECT_LE(seeds[s][i], joint.upperLimit) << "seed " << s << " joint " << i;
      if (i != 1 && i != 2) {
        EXPECT_EQ(seeds[s][i], q0()[i]) << "seed " << s << " joint " << i;
      }
    }
    for (std::size_t t = 0; t < s; ++t) EXPECT_NE(seeds[s], seeds[t]) << s << " and " << t;
  }
  // The TX60's shoulder and elbow range over ±120°: 1/6, 1/2, 5/6 of it is −80°, 0°, 80°.
  EXPECT_NEAR(seeds[0][1], -80.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(seeds[4][2], 0.0, 1e-12);
  EXPECT_NEAR(seeds[8][2], 80.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(ReachHeight, ANearbyHeightIsReachedStraightBelowTheStartsTool) {
  const Model& model = test_support::paperRobot();
  PositionIkWorkspace ik(model);
  const Vec3 from = toolPositionInR(model, q0(), ik);
  Eigen::VectorXd q;
  ASSERT_TRUE(reachHeight(model, q0(), from.z() + 0.1, PositionIkOptions{}, ik, q));
  const Vec3 to = toolPositionInR(model, q, ik);
  EXPECT_LT((to - Vec3(from.x(), from.y(), from.z() + 0.1)).norm(), 1e-6);
}

TEST(ReachHeight, LowHeightsAreReachedAndAnOutOfReachOneIsNot) {
  const Model& model = test_support::paperRobot();
  PositionIkWorkspace ik(model);
  Eigen::VectorXd q;
  for (const double height : {0.0, 0.2, 0.4}) {
    ASSERT_TRUE(reachHeight(model, q0(), height, PositionIkOptions{}, ik, q)) << height;
    EXPECT_NEAR(toolPositionInR(model, q, ik).z(), height, 1e-6) << height;
  }
  EXPECT_FALSE(reachHeight(model, q0(), 3.0, PositionIkOptions{}, ik, q));
}
