// The readable report of `tipover model` (without --json).
#pragma once

#include <string>

#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

// Aligned text with units: files, mass and COM without payload, links, frames M and R, the
// arm joints with their limits, wheels, support polygon, what was detected, warnings.
[[nodiscard]] std::string modelText(const LoadedRobot& robot);

}  // namespace tipover
