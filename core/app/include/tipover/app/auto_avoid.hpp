// Tipover Studio's auto-avoid as the simulator (issue 9, item 5): avoidanceScenario()
// (core/paper_cases.hpp) from the edited state, run by the core's simulate() until the status is
// safe, the user stops it, or the time set. Shared by the GUI's worker and the soak test.
#pragma once

#include <optional>

#include "tipover/core/simulate.hpp"

namespace tipover {

// The first sample after the start whose status is Safe (TOM_max below TOM_2 and the traction
// enough: Algorithm 1, line 19, nothing left to avoid); the last sample when there is none.
[[nodiscard]] int firstSafeSample(const SimulationHistory& history);

// simulate(model, scenario, control), ended at firstSafeSample(): the run up to there (the
// simulation is causal, so it is the same run stopped at that instant), in one run: it sets
// control.stopAt for the run and clears it after. Nothing when cancelled.
[[nodiscard]] std::optional<Simulation> simulateUntilSafe(const Model& model,
                                                          const Scenario& scenario,
                                                          SimulationControl& control);

}  // namespace tipover
