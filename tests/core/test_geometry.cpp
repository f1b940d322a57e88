// The geometry module against closed forms: the area centroid of shapes whose centroid is
// known, the convexity check and its defects, the convex hull of points with interior and
// edge points, Eq. 1's vehicle pose against rotations composed with Eigen, the margin band on
// each side of its bounds, and degrees.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <vector>

#include "support/checks.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/parameters.hpp"

namespace tipover {
namespace {

using test::allNear;

TEST(Geometry, AreaCentroidOfARectangleAndATriangle) {
  const std::vector<Vec2> rectangle = {{1.0, -1.0}, {3.0, -1.0}, {3.0, 2.0}, {1.0, 2.0}};
  EXPECT_DOUBLE_EQ(signedArea(rectangle), 6.0);
  EXPECT_TRUE(allNear(Vec2(2.0, 0.5), areaCentroid(rectangle), 1e-15));
  // A triangle's area centroid is the mean of its vertices; an L of two rectangles the
  // area-weighted mean of theirs, (2·(1, 0.5) + 2·(0.5, 2)) / 4, not the vertices' mean.
  const std::vector<Vec2> triangle = {{0.0, 0.0}, {3.0, 0.0}, {0.0, 6.0}};
  EXPECT_TRUE(allNear(Vec2(1.0, 2.0), areaCentroid(triangle), 1e-15));
  const std::vector<Vec2> ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(allNear(Vec2(0.75, 1.25), areaCentroid(ell), 1e-15));
  EXPECT_LT(signedArea({{0, 0}, {0, 1}, {1, 0}}), 0.0);  // clockwise
}

TEST(Geometry, ConvexityDefectsNameTheVertex) {
  using Kind = PolygonDefect::Kind;
  EXPECT_FALSE(convexCounterclockwiseDefect({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).has_value());
  EXPECT_EQ(convexCounterclockwiseDefect({{0, 0}, {1, 0}})->kind, Kind::TooFewVertices);
  const auto clockwise = convexCounterclockwiseDefect({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_EQ(clockwise->kind, Kind::NotConvex);
  const auto dent = convexCounterclockwiseDefect({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}});
  ASSERT_TRUE(dent.has_value());
  EXPECT_EQ(dent->kind, Kind::NotConvex);
  EXPECT_EQ(dent->vertex, 2);
  const auto coincident = convexCounterclockwiseDefect({{0, 0}, {1, 0}, {1, 0}, {0, 1}});
  EXPECT_EQ(coincident->kind, Kind::CoincidentVertices);
  EXPECT_EQ(coincident->vertex, 1);
  // A pentagram turns left at every vertex but winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double angle = 2.0 * std::numbers::pi * (2 * k) / 5.0;
    star.emplace_back(std::cos(angle), std::sin(angle));
  }
  EXPECT_EQ(convexCounterclockwiseDefect(star)->kind, Kind::WindsMoreThanOnce);
}

TEST(Geometry, ConvexHullKeepsTheCornersCounterclockwise) {
  // A six-wheeler: middle wheels on the long edges, one point inside.
  const std::vector<Vec2> points = {{0.5, 0.3},  {-0.5, 0.3}, {0.0, 0.3}, {-0.5, -0.3},
                                    {0.0, -0.3}, {0.5, -0.3}, {0.1, 0.0}};
  const std::vector<int> hull = convexHull(points);
  EXPECT_EQ(hull, (std::vector<int>{0, 1, 3, 5}));
  std::vector<Vec2> corners;
  for (int i : hull) corners.push_back(points[i]);
  EXPECT_FALSE(convexCounterclockwiseDefect(corners).has_value());
}

TEST(Geometry, VehiclePoseIsRyOfMinusSlopeThenRzOfHeading) {
  for (const double slope : {0.0, 0.1, -0.4}) {
    for (const double heading : {0.0, 0.7, -2.5}) {
      const Mat3 expected =
          (Eigen::AngleAxisd(-slope, Vec3::UnitY()) * Eigen::AngleAxisd(heading, Vec3::UnitZ()))
              .toRotationMatrix();
      const Pose pose = vehicleInWorld(slope, heading, Vec3(1.0, 2.0, 3.0));
      EXPECT_TRUE(allNear(expected, pose.rotation, 1e-15));
      EXPECT_TRUE(allNear(Vec3(1.0, 2.0, 3.0), pose.translation, 0.0));
    }
  }
}

TEST(Geometry, MarginBandAndDegrees) {
  const TipOverMargins margins{-10.0, -600.0};
  EXPECT_EQ(marginBand(-600.1, margins), MarginBand::Safe);
  EXPECT_EQ(marginBand(-600.0, margins), MarginBand::TriggerBand);
  EXPECT_EQ(marginBand(-10.0, margins), MarginBand::TriggerBand);
  EXPECT_EQ(marginBand(-9.9, margins), MarginBand::PastTom1);
  EXPECT_DOUBLE_EQ(degrees(std::numbers::pi / 2), 90.0);
  EXPECT_DOUBLE_EQ(radians(180.0), std::numbers::pi);
}

}  // namespace
}  // namespace tipover
