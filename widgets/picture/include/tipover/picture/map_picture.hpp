// The picture of a stability map (core/io map_json.hpp) as `tipover map` and the studio's Map
// panel draw it: TOM_max over its axes, the TOM_2, TOM_1 and 0 contours, the base state marked.
#pragma once

#include "tipover/core/sweep.hpp"
#include "tipover/io/map_json.hpp"
#include "tipover/picture/heat_map.hpp"

namespace tipover {

[[nodiscard]] HeatMap heatMapOf(const MapLayout& layout, const SweepResult& result);

}  // namespace tipover
