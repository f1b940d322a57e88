// travel(), firstTippingSample(), tipIllustrationAngle(): the platform's integrated pose against
// closed forms (constant velocity: a straight line; constant yaw rate: a circle of radius
// v/ω about its centre; a velocity ramp: x = v₀t + at²/2), and where the run
// tipped against the samples' TOM_max.
#include <gtest/gtest.h>

#include <cmath>

#include "tipover/app/travel.hpp"

namespace tipover {
namespace {

// A history of `samples` instants dt apart with ξ(t) = velocity + t · acceleration and the
// heading φ₀ + ω t (the simulator's trapezoid is exact for a linear ω).
SimulationHistory history(int samples, double dt, const Eigen::Vector3d& velocity,
                          const Eigen::Vector3d& acceleration, double heading0) {
  SimulationHistory h;
  h.platformVelocity.resize(3, samples);
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    h.time.push_back(t);
    h.platformVelocity.col(k) = velocity + t * acceleration;
    h.heading.push_back(heading0 + velocity.z() * t + 0.5 * acceleration.z() * t * t);
  }
  return h;
}

TEST(Travel, AConstantVelocityIsAStraightLineAlongTheHeading) {
  const double heading = 0.7;
  const auto poses = travel(history(201, 0.01, {0.4, -0.1, 0.0}, Eigen::Vector3d::Zero(), heading));
  ASSERT_EQ(poses.size(), 201u);
  for (std::size_t k = 0; k < poses.size(); k += 20) {
    const double t = 0.01 * static_cast<double>(k);
    // R(φ) [v_x, v_y] t
    EXPECT_NEAR(poses[k].x, (std::cos(heading) * 0.4 + std::sin(heading) * 0.1) * t, 1e-12);
    EXPECT_NEAR(poses[k].y, (std::sin(heading) * 0.4 - std::cos(heading) * 0.1) * t, 1e-12);
    EXPECT_DOUBLE_EQ(poses[k].heading, heading);
  }
}

TEST(Travel, AConstantYawRateIsACircleOfRadiusVOverOmega) {
  const double v = 0.5;
  const double omega = 0.8;
  const double heading0 = -0.3;
  // Long enough for more than a full turn (2π / 0.8 ≈ 7.9 s), with coarse steps.
  const auto poses =
      travel(history(1001, 0.01, {v, 0.0, omega}, Eigen::Vector3d::Zero(), heading0));
  const double radius = v / omega;
  // The centre lies to the left of the start: R(φ₀) [0, r].
  const double cx = -std::sin(heading0) * radius;
  const double cy = std::cos(heading0) * radius;
  for (std::size_t k = 0; k < poses.size(); k += 50) {
    const double phi = heading0 + omega * 0.01 * static_cast<double>(k);
    EXPECT_NEAR(poses[k].x, cx + radius * std::sin(phi), 1e-9) << k;
    EXPECT_NEAR(poses[k].y, cy - radius * std::cos(phi), 1e-9) << k;
    EXPECT_NEAR(std::hypot(poses[k].x - cx, poses[k].y - cy), radius, 1e-9);
  }
}

TEST(Travel, ALinearVelocityRampCoversVTPlusHalfATSquared) {
  const auto poses = travel(history(301, 0.01, {0.3, 0.0, 0.0}, {-0.1, 0.0, 0.0}, 0.0));
  for (std::size_t k = 0; k < poses.size(); k += 30) {
    const double t = 0.01 * static_cast<double>(k);
    EXPECT_NEAR(poses[k].x, 0.3 * t - 0.05 * t * t, 1e-12);
    EXPECT_NEAR(poses[k].y, 0.0, 1e-15);
  }
}

TEST(Travel, AnEmptyHistoryHasNoPoses) { EXPECT_TRUE(travel(SimulationHistory{}).empty()); }

TEST(Travel, TheRunTippedAtTheFirstSampleWithTomMaxAboveZero) {
  SimulationHistory h;
  h.time = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  h.tomMax = {-5.0, -1.0, 2.0, -1.0, 0.5, 3.0, -4.0};
  EXPECT_FALSE(firstTippingSample(h, 0).has_value());
  EXPECT_FALSE(firstTippingSample(h, 1).has_value());
  EXPECT_EQ(firstTippingSample(h, 2), 2);
  // Once tipped, it stays the first, through samples where TOM_max is back below 0.
  EXPECT_EQ(firstTippingSample(h, 3), 2);
  EXPECT_EQ(firstTippingSample(h, 6), 2);
  EXPECT_FALSE(firstTippingSample(h, 7).has_value());
  EXPECT_FALSE(firstTippingSample(h, -1).has_value());
}

TEST(Travel, TheIllustrationTurnsWithConstantAccelerationThenRests) {
  EXPECT_DOUBLE_EQ(tipIllustrationAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(tipIllustrationAngle(-1.0), 0.0);
  EXPECT_NEAR(tipIllustrationAngle(0.5), 0.5 * 1.5 * 0.25, 1e-15);
  // θ = ½ α t² reaches 0.6 rad at t = √(2 · 0.6 / 1.5) ≈ 0.894 s and stays.
  EXPECT_NEAR(tipIllustrationAngle(std::sqrt(0.8)), 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(tipIllustrationAngle(5.0), 0.6);
}

}  // namespace
}  // namespace tipover
