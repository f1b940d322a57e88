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

// The picture's bytes (PNG, 1000 × 700 pixels; or SVG text). Throws std::runtime_error when
// Qt cannot encode it. Creates an offscreen QGuiApplication when there is none.
[[nodiscard]] std::string heatMapPng(const HeatMap& map);
[[nodiscard]] std::string heatMapSvg(const HeatMap& map);

}  // namespace tipover
