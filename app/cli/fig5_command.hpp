// `tipover paper fig5`: the data behind the paper's Fig. 5(b)–(h), the vehicle's drive torques
// and the arm's joint torques, angles and rates over time (docs/theory.md, "Fig. 5: drive
// and joint torques").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {

// One simulated run and the scenario it ran (to re-evaluate its recorded states).
struct Fig5Run {
  std::string prefix;  // column prefix, e.g. "case2_scheme1_"
  Scenario scenario;
  Simulation simulation;
};

// The runs side by side: t, then per run drive_1 … drive_m (N·m, one per polygon vertex),
// tau_1 … tau_n (N·m or N), q1 … qn, qd1 … qdn. The runs must have as many samples.
[[nodiscard]] std::string fig5Csv(const Model& model, const std::vector<Fig5Run>& runs);

// Simulates case 1 (scheme 1) and case 2 (schemes 1 and 2) with the scenarios `scenarioOf`
// makes, writes fig5Csv to `path` (atomically) and returns the line to print.
using PaperScenarioMaker = std::function<Scenario(int caseNumber, AvoidanceScheme scheme)>;
[[nodiscard]] std::string writeFig5(const Model& model, const PaperScenarioMaker& scenarioOf,
                                    const std::string& path);

}  // namespace tipover
