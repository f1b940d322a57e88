#include "tipover/app/auto_avoid.hpp"

namespace tipover {
namespace {

// Nothing left to avoid at `sample`, after the start.
bool safeAfterStart(const SimulationHistory& history, long sample) {
  return sample >= 1 && history.status[static_cast<std::size_t>(sample)] == TipOverStatus::Safe;
}

}  // namespace

int firstSafeSample(const SimulationHistory& history) {
  for (int k = 1; k < history.samples(); ++k)
    if (safeAfterStart(history, k)) return k;
  return history.samples() - 1;
}

std::optional<Simulation> simulateUntilSafe(const Model& model, const Scenario& scenario,
                                            SimulationControl& control) {
  // One run, ended by the simulator at the first safe sample.
  control.stopAt = safeAfterStart;
  std::optional<Simulation> run = simulate(model, scenario, control);
  control.stopAt = nullptr;
  return run;
}

}  // namespace tipover
