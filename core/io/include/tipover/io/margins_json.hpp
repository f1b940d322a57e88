// `tipover margins --json`: the margins of one state (tipover/core/margins.hpp) as one JSON
// object. README.md, "The CLI", lists its keys.
#pragma once

#include <string>

#include "tipover/core/margins.hpp"
#include "tipover/core/model.hpp"

namespace tipover {

// Indented JSON text ending in a newline. Masses in kg, forces in N, accelerations in m/s²,
// yaw rates in rad/s, radii in m, slopes and headings in degrees. A margin that is not
// bounded has null change, value and axis, and a reason.
[[nodiscard]] std::string marginsJson(const Model& model, const MarginOptions& options,
                                      const Margins& margins);

}  // namespace tipover
