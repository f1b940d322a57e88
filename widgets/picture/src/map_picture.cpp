#include "tipover/picture/map_picture.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace tipover {

HeatMap heatMapOf(const MapLayout& layout, const SweepResult& result) {
  HeatMap map;
  const MapAxisLayout& x = layout.axes[0];
  map.x = x.values;
  map.xLabel = x.label;
  map.title = "TOM_max of " + layout.robot + " over " + (x.joint.empty() ? x.parameter : x.joint);
  map.valueLabel = "TOM_max (N·m)";
  map.values = result.tomMax;
  map.marked = x.base >= x.values.front() && x.base <= x.values.back();
  map.markX = x.base;
  if (layout.axes.size() == 2) {
    const MapAxisLayout& y = layout.axes[1];
    map.y = y.values;
    map.yLabel = y.label;
    map.title += " × " + (y.joint.empty() ? y.parameter : y.joint);
    map.marked = map.marked && y.base >= y.values.front() && y.base <= y.values.back();
    map.markY = y.base;
  } else {
    map.markY = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < x.values.size(); ++i)
      if (x.values[i] == x.base) map.markY = result.tomMax[i];
    map.marked = map.marked && std::isfinite(map.markY);
  }
  map.markLabel = "base state";
  const auto level = [](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%g", v);
    return std::string(t);
  };
  map.levels = {{layout.tom2, "TOM_2 = " + level(layout.tom2) + " N·m (avoidance)"},
                {layout.tom1, "TOM_1 = " + level(layout.tom1) + " N·m (stop)"},
                {0.0, "0 (tipping)"}};
  return map;
}

}  // namespace tipover
