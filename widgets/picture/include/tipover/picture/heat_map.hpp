// A stability map as a picture: over two parameters a heat map of one value per cell with a
// colour bar, contour lines at given levels and a marked point; over one parameter the value
// as a curve with the levels as horizontal lines. Drawn with QPainter (PNG through QImage, SVG
// through QSvgGenerator); no Qt type in this header.
#pragma once

#include <string>
#include <vector>

namespace tipover {

struct HeatMapLevel {
  double value = 0.0;
  std::string label;  // "TOM_2 = -600 N·m (avoidance starts)"
};

struct HeatMap {
  std::string title;
  std::string xLabel, yLabel;        // the parameters with their units
  std::string valueLabel;            // the colour bar's (or the curve's) quantity and unit
  std::vector<double> x;             // cell centres along x, increasing
  std::vector<double> y;             // along y; empty for a map over one parameter
  std::vector<double> values;        // x fastest: values[i + x.size() * j]; NaN: no value
  std::vector<HeatMapLevel> levels;  // drawn as contours (dashed, solid, bold in turn)
  bool marked = false;               // mark the point (markX, markY): the base state
  double markX = 0.0, markY = 0.0;
  std::string markLabel;
};

// The colour of t in [0, 1] on the maps' scale: blue (far from tipping) through pale yellow
// to red; and the colour of a value of `map` (its finite values' range spans the scale).
struct HeatMapColour {
  int red = 0, green = 0, blue = 0;
};
[[nodiscard]] HeatMapColour heatMapColour(double t);
[[nodiscard]] HeatMapColour heatMapColour(const HeatMap& map, double value);

// The picture's size in pixels, and the cell (i + x.size() · j) under the point (px, py) of
// it; -1 outside the cells.
inline constexpr int kHeatMapWidth = 1000, kHeatMapHeight = 700;
[[nodiscard]] long heatMapCellAt(const HeatMap& map, double px, double py);
// Where the point (x, y) in the map's units is drawn in the picture.
struct HeatMapPoint {
  double px = 0.0, py = 0.0;
};
[[nodiscard]] HeatMapPoint heatMapPointAt(const HeatMap& map, double x, double y);

// The picture's bytes (PNG, kHeatMapWidth × kHeatMapHeight pixels; or SVG text). Throws
// std::runtime_error when Qt cannot encode it. Creates an offscreen QGuiApplication when there is
// none.
[[nodiscard]] std::string heatMapPng(const HeatMap& map);
[[nodiscard]] std::string heatMapSvg(const HeatMap& map);

}  // namespace tipover
