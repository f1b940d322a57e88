// `tipover paper fig5a` and `fig6`: several simulated runs side by side as one CSV.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {

// One run and the prefix of its columns.
struct FigureRun {
  std::string prefix;
  Simulation simulation;
};

// t, then each run's columns under its prefix: with `allColumns` tom_i, dtom_i, support_i,
// q_j, qd_j and sqrt_sigma; else only the TOM of axis 1, named by the prefix alone.
[[nodiscard]] std::string figureCsv(const Model& model, const std::vector<FigureRun>& runs,
                                    bool allColumns);

}  // namespace tipover
