// The heat map drawn by a painter of the caller's (a widget's), in the picture's coordinates
// (kHeatMapWidth × kHeatMapHeight; scale the painter to fit): the same drawing as the PNG and
// SVG files.
#pragma once

#include <QPainter>

#include "tipover/picture/heat_map.hpp"

namespace tipover {

// Throws std::invalid_argument when the values do not fit the axes.
void paintHeatMap(QPainter& painter, const HeatMap& map);

}  // namespace tipover
