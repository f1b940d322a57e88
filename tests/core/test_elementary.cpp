// The inlined sin, cos, atan and right-half-plane atan2 against the C library's, which rounds
// them correctly or within an ulp: at most one ulp apart on seeded random arguments over every
// range the reductions treat apart (the kernels' |x| ≤ π/4, near multiples of π/2 where sin or
// cos cancels, joint angles to ±1000 rad, tangents from 1e-12 to 1e20, x over 24 decades), and
// the same values where the library takes over (huge, infinite, NaN) and at signed zeros.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tipover/core/elementary.hpp"

namespace tipover {
namespace {

constexpr int kSamples = 200000;

// |a − b| in units of the last place of b.
double ulpsApart(double a, double b) {
  if (a == b) return 0.0;
  const double spacing =
      std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / spacing;
}

void expectSineCosineWithinAnUlp(double x) {
  const SineCosine sc = sineCosine(x);
  EXPECT_LE(ulpsApart(sc.sin, std::sin(x)), 1.0) << "sin " << x;
  EXPECT_LE(ulpsApart(sc.cos, std::cos(x)), 1.0) << "cos " << x;
}

TEST(Elementary, SineCosineWithinAnUlpOfTheLibrary) {
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> kernel(-std::numbers::pi / 4, std::numbers::pi / 4);
  std::uniform_real_distribution<double> joint(-1000.0, 1000.0);
  std::uniform_int_distribution<int> quarterTurns(-600, 600);
  std::uniform_real_distribution<double> nearby(-1e-6, 1e-6);
  for (int k = 0; k < kSamples; ++k) {
    expectSineCosineWithinAnUlp(kernel(random));
    expectSineCosineWithinAnUlp(joint(random));
    expectSineCosineWithinAnUlp(quarterTurns(random) * std::numbers::pi / 2 + nearby(random));
    if (HasFailure()) return;
  }
  for (int n = -8; n <= 8; ++n) expectSineCosineWithinAnUlp(n * std::numbers::pi / 2);
}

TEST(Elementary, SineCosineOfSpecialArguments) {
  const SineCosine zero = sineCosine(0.0), negativeZero = sineCosine(-0.0);
  EXPECT_EQ(zero.sin, 0.0);
  EXPECT_FALSE(std::signbit(zero.sin));
  EXPECT_TRUE(std::signbit(negativeZero.sin));
  EXPECT_EQ(zero.cos, 1.0);
  for (const double x : {1e6, -3e9, 1e300}) {
    EXPECT_EQ(sineCosine(x).sin, std::sin(x)) << x;
    EXPECT_EQ(sineCosine(x).cos, std::cos(x)) << x;
  }
  EXPECT_TRUE(std::isnan(sineCosine(std::numeric_limits<double>::infinity()).sin));
  EXPECT_TRUE(std::isnan(sineCosine(std::numeric_limits<double>::quiet_NaN()).cos));
}

TEST(Elementary, ArcTangentWithinAnUlpOfTheLibrary) {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> angle(-std::numbers::pi / 2, std::numbers::pi / 2);
  std::uniform_real_distribution<double> decades(-12.0, 20.0);
  for (int k = 0; k < kSamples; ++k) {
    const double tangent = std::tan(angle(random));
    EXPECT_LE(ulpsApart(arcTangent(tangent), std::atan(tangent)), 1.0) << tangent;
    const double wide = std::copysign(std::pow(10.0, decades(random)), tangent);
    EXPECT_LE(ulpsApart(arcTangent(wide), std::atan(wide)), 1.0) << wide;
    if (HasFailure()) return;
  }
  // The interval bounds of the reduction, from both sides.
  for (const double bound : {0.4375, 0.6875, 1.1875, 2.4375}) {
    for (const double x : {std::nextafter(bound, 0.0), bound, -bound}) {
      EXPECT_LE(ulpsApart(arcTangent(x), std::atan(x)), 1.0) << x;
    }
  }
  // atan(y / x) as atan2 in the right half-plane, over twenty-four decades of x.
  std::uniform_real_distribution<double> scale(-12.0, 12.0);
  for (int k = 0; k < kSamples; ++k) {
    const double x = std::pow(10.0, scale(random));
    const double y = x * std::tan(angle(random));
    EXPECT_LE(ulpsApart(arcTangentOf(y, x), std::atan2(y, x)), 1.0) << y << " / " << x;
    if (HasFailure()) return;
  }
  EXPECT_EQ(arcTangentOf(1e300, 1e-300), std::atan2(1e300, 1e-300));
  EXPECT_TRUE(std::signbit(arcTangent(-0.0)));
  EXPECT_EQ(arcTangent(1e300), std::atan(1e300));
  EXPECT_EQ(arcTangent(-std::numeric_limits<double>::infinity()), -std::numbers::pi / 2);
  EXPECT_TRUE(std::isnan(arcTangent(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace tipover
