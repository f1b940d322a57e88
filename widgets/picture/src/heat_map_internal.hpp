// The pieces of a heat map picture (private to tipover_picture): ticks, colours, contours.
#pragma once

#include <QColor>
#include <QLineF>
#include <QPointF>
#include <QRectF>
#include <vector>

#include "tipover/picture/heat_map.hpp"

namespace tipover::picture {

// Fonts need a QGuiApplication; the CLI has none, so one is made offscreen, without the
// start-up notes Qt prints (a missing XDG_RUNTIME_DIR).
void ensureGuiApplication();

// About `wanted` round tick values within [low, high].
[[nodiscard]] std::vector<double> niceTicks(double low, double high, int wanted);

// The colour of t in [0, 1]: blue (far from tipping) through pale yellow to red.
[[nodiscard]] QColor colourAt(double t);

// The finite values' range, widened so that it is never empty.
struct Range {
  double low = 0.0, high = 1.0;
  [[nodiscard]] double fraction(double v) const { return (v - low) / (high - low); }
};
[[nodiscard]] Range valueRange(const HeatMap& map);

// Maps data coordinates to the plot's pixels.
struct Frame {
  QRectF plot;
  double x0, x1, y0, y1;
  [[nodiscard]] QPointF at(double x, double y) const {
    return {plot.left() + (x - x0) / (x1 - x0) * plot.width(),
            plot.bottom() - (y - y0) / (y1 - y0) * plot.height()};
  }
};

// The plot's frame in the picture (kHeatMapWidth × kHeatMapHeight) and the cell edges.
[[nodiscard]] Frame frameOf(const HeatMap& map, const Range& range);
// Cell i spans from the midpoint to its left neighbour to the one to its right.
[[nodiscard]] double edge(const std::vector<double>& centres, std::size_t i);

// The segments of the level's contour over the cell centres (marching squares), in data
// coordinates.
[[nodiscard]] std::vector<QLineF> contourSegments(const HeatMap& map, double level);

}  // namespace tipover::picture
