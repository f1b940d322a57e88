// Plane geometry of the support polygon, Eq. 1's poses and units, each coded once: the
// loader, the model, the evaluation and the scene all call these.
#pragma once

#include <numbers>
#include <optional>
#include <vector>

#include "tipover/core/model.hpp"

namespace tipover {

struct TipOverMargins;

// Radians ↔ degrees.
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
[[nodiscard]] constexpr double degrees(double radians) { return radians / kRadiansPerDegree; }
[[nodiscard]] constexpr double radians(double degrees) { return degrees * kRadiansPerDegree; }

// The one tolerance of the polygon tests: a turn counts as left when the cross product of the
// two edges exceeds this fraction of the product of their lengths (the sine of the angle).
inline constexpr double kTurnTolerance = 1e-9;

// a × b, the z component of the cross product of two plane vectors.
[[nodiscard]] inline double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Whether the path a → b → c turns left (counterclockwise) by more than kTurnTolerance.
[[nodiscard]] bool turnsLeft(const Vec2& a, const Vec2& b, const Vec2& c);

// Why a polygon is not strictly convex and counterclockwise; nullopt when it is.
struct PolygonDefect {
  enum class Kind { TooFewVertices, CoincidentVertices, NotConvex, WindsMoreThanOnce };
  Kind kind = Kind::TooFewVertices;
  int vertex = 0;  // the first vertex at fault (CoincidentVertices: this one and the next)
};
// Strictly convex and counterclockwise seen from +z: at least 3 vertices, none coinciding
// with the next, every turn to the left (turnsLeft), turning once around in total.
[[nodiscard]] std::optional<PolygonDefect> convexCounterclockwiseDefect(
    const std::vector<Vec2>& polygon);

// The polygon's signed area (positive counterclockwise), m², and its area centroid (shoelace
// formula). The centroid of a polygon with no area is the mean of its vertices.
[[nodiscard]] double signedArea(const std::vector<Vec2>& polygon);
[[nodiscard]] Vec2 areaCentroid(const std::vector<Vec2>& polygon);

// Indices of the points that are corners of their convex hull, counterclockwise, starting
// from the lowest index among them (Andrew's monotone chain). Points on an edge of the hull
// (within kTurnTolerance) are not corners.
[[nodiscard]] std::vector<int> convexHull(const std::vector<Vec2>& points);

// Eq. 1: the pose of frame M in W for a vehicle at `positionInWorld` (O_M in W) on a slope of
// pitch θ_m = `slope` about y_W, yawed by φ_m = `heading` in the slope plane:
// W_M T = W_S T(θ_m) · S_M T(φ_m) with S tilted about y.
[[nodiscard]] Pose vehicleInWorld(double slope, double heading,
                                  const Vec3& positionInWorld = Vec3::Zero());

// Where a TOM lies against Algorithm 1's margins.
enum class MarginBand {
  Safe,         // TOM < TOM_2: far from tipping
  TriggerBand,  // TOM_2 <= TOM <= TOM_1: avoidance runs
  PastTom1,     // TOM > TOM_1: stop
};
[[nodiscard]] MarginBand marginBand(double tom, const TipOverMargins& margins);

}  // namespace tipover
