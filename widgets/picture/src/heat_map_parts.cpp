#include <algorithm>
#include <array>
#include <cmath>

#include "heat_map_internal.hpp"

namespace tipover::picture {

std::vector<double> niceTicks(double low, double high, int wanted) {
  const double span = high - low;
  if (!(span > 0.0)) return {low};
  const double raw = span / std::max(1, wanted);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double factor : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = factor * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(low / step - 1e-9) * step; t <= high + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

}  // namespace tipover::picture

namespace tipover {

HeatMapColour heatMapColour(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{49, 54, 149}, {116, 173, 209}, {255, 255, 191}, {244, 109, 67}, {165, 0, 38}}};
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(k);
  const auto mix = [&](std::size_t c) {
    return static_cast<int>(std::lround(kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c])));
  };
  return {mix(0), mix(1), mix(2)};
}

HeatMapColour heatMapColour(const HeatMap& map, double value) {
  const picture::Range range = picture::valueRange(map);
  return heatMapColour(range.fraction(value));
}

}  // namespace tipover

namespace tipover::picture {

QColor colourAt(double t) {
  const HeatMapColour c = heatMapColour(t);
  return {c.red, c.green, c.blue};
}

Range valueRange(const HeatMap& map) {
  Range range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const double v : map.values) {
    if (!std::isfinite(v)) continue;
    range.low = std::min(range.low, v);
    range.high = std::max(range.high, v);
  }
  if (!std::isfinite(range.low)) return {0.0, 1.0};
  if (range.high - range.low < 1e-9 * std::max(1.0, std::abs(range.high))) {
    range.low -= 1.0;
    range.high += 1.0;
  }
  return range;
}

std::vector<QLineF> contourSegments(const HeatMap& map, double level) {
  std::vector<QLineF> segments;
  const std::size_t nx = map.x.size(), ny = map.y.size();
  const auto value = [&](std::size_t i, std::size_t j) { return map.values[i + nx * j]; };
  // The point on the edge from corner a to corner b where the value crosses the level.
  const auto cross = [&](double xa, double ya, double va, double xb, double yb, double vb) {
    const double s = (level - va) / (vb - va);
    return QPointF(xa + s * (xb - xa), ya + s * (yb - ya));
  };
  for (std::size_t j = 0; j + 1 < ny; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      const std::array<double, 4> xs = {map.x[i], map.x[i + 1], map.x[i + 1], map.x[i]};
      const std::array<double, 4> ys = {map.y[j], map.y[j], map.y[j + 1], map.y[j + 1]};
      const std::array<double, 4> vs = {value(i, j), value(i + 1, j), value(i + 1, j + 1),
                                        value(i, j + 1)};
      if (!std::all_of(vs.begin(), vs.end(), [](double v) { return std::isfinite(v); })) continue;
      std::vector<QPointF> points;
      for (std::size_t e = 0; e < 4; ++e) {
        const std::size_t f = (e + 1) % 4;
        if ((vs[e] < level) != (vs[f] < level))
          points.push_back(cross(xs[e], ys[e], vs[e], xs[f], ys[f], vs[f]));
      }
      if (points.size() == 2) segments.emplace_back(points[0], points[1]);
      if (points.size() == 4) {  // a saddle: pair the crossings by the centre's side
        const double centre = (vs[0] + vs[1] + vs[2] + vs[3]) / 4.0;
        const bool firstBelow = vs[0] < level;
        const bool joinAdjacent = (centre < level) == firstBelow;
        segments.emplace_back(points[0], points[joinAdjacent ? 3 : 1]);
        segments.emplace_back(points[2], points[joinAdjacent ? 1 : 3]);
      }
    }
  }
  return segments;
}

}  // namespace tipover::picture
