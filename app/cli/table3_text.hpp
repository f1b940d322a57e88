// The text of `tipover paper table3` (without --json).
#pragma once

#include <string>
#include <vector>

#include "tipover/io/scenario_json.hpp"

namespace tipover {

// Table 3 beside ours in both readings: the paper's |ΔTOM|max and TOM_max against our end of
// run (reading a) and our run maxima (reading b); its sqrt(Σσ/N_t) against ours, a run
// quantity in both (docs/theory.md, "Table 3"); and the arm's x position x_R (m), as fitted.
[[nodiscard]] std::string table3Text(const std::vector<Table3Comparison>& rows, double fittedArmX);

}  // namespace tipover
