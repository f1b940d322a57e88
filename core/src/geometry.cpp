#include "tipover/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tipover/core/elementary.hpp"
#include "tipover/core/parameters.hpp"

namespace tipover {

bool turnsLeft(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, bc = c - b;
  return cross2(ab, bc) > kTurnTolerance * ab.norm() * bc.norm();
}

std::optional<PolygonDefect> convexCounterclockwiseDefect(const std::vector<Vec2>& polygon) {
  using Kind = PolygonDefect::Kind;
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return PolygonDefect{Kind::TooFewVertices, 0};
  double turning = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const Vec2& c = polygon[(i + 2) % n];
    if ((b - a).norm() < kTurnTolerance) return PolygonDefect{Kind::CoincidentVertices, i};
    if ((c - b).norm() < kTurnTolerance)
      return PolygonDefect{Kind::CoincidentVertices, (i + 1) % n};
    if (!turnsLeft(a, b, c)) return PolygonDefect{Kind::NotConvex, (i + 1) % n};
    turning += std::atan2(cross2(b - a, c - b), (b - a).dot(c - b));
  }
  // A polygon that winds more than once turns left everywhere too; its total turn betrays it.
  if (std::abs(turning - 2.0 * std::numbers::pi) > 1e-6)
    return PolygonDefect{Kind::WindsMoreThanOnce, 0};
  return std::nullopt;
}

double signedArea(const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  double twiceArea = 0.0;
  for (std::size_t i = 0; i < n; ++i) twiceArea += cross2(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twiceArea;
}

Vec2 areaCentroid(const std::vector<Vec2>& polygon) {
  // Shoelace: C = Σ (p_i + p_{i+1}) (p_i × p_{i+1}) / (6 A).
  const std::size_t n = polygon.size();
  Vec2 weighted = Vec2::Zero();
  Vec2 mean = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    weighted += cross2(a, b) * (a + b);
    mean += a / static_cast<double>(n);
  }
  const double area = signedArea(polygon);
  return area != 0.0 ? Vec2(weighted / (6.0 * area)) : mean;
}

std::vector<int> convexHull(const std::vector<Vec2>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return points[a].x() < points[b].x() ||
           (points[a].x() == points[b].x() && points[a].y() < points[b].y());
  });
  if (n < 3) return order;
  // Andrew's monotone chain: the lower hull left to right, then the upper hull back.
  std::vector<int> hull;
  const auto build = [&](auto first, auto last, std::size_t floor) {
    for (auto it = first; it != last; ++it) {
      while (hull.size() >= floor + 2 &&
             !turnsLeft(points[hull[hull.size() - 2]], points[hull.back()], points[*it])) {
        hull.pop_back();
      }
      hull.push_back(*it);
    }
  };
  build(order.begin(), order.end(), 0);
  const std::size_t lower = hull.size() - 1;
  build(order.rbegin() + 1, order.rend(), lower);
  hull.pop_back();  // the first point again
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  return hull;
}

Pose vehicleInWorld(double slope, double heading, const Vec3& positionInWorld) {
  // Eq. 1: W_S R = R_y(−θ_m) (the ground pitched by θ_m), S_M R = R_z(φ_m).
  const auto [st, ct] = sineCosine(slope);
  const auto [sp, cp] = sineCosine(heading);
  Pose pose;
  pose.rotation << ct * cp, -ct * sp, -st,  //
      sp, cp, 0.0,                          //
      st * cp, -st * sp, ct;
  pose.translation = positionInWorld;
  return pose;
}

MarginBand marginBand(double tom, const TipOverMargins& margins) {
  // Algorithm 1: avoidance while TOM_2 <= TOM_max <= TOM_1, stop past TOM_1.
  if (tom > margins.tom1) return MarginBand::PastTom1;
  if (tom >= margins.tom2) return MarginBand::TriggerBand;
  return MarginBand::Safe;
}

}  // namespace tipover
