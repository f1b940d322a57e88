#include "tipover/app/auto_avoid.hpp"

namespace tipover {

int firstSafeSample(const SimulationHistory& history) {
  for (int k = 1; k < history.samples(); ++k)
    if (history.status[static_cast<std::size_t>(k)] == TipOverStatus::Safe) return k;
  return history.samples() - 1;
}

std::optional<Simulation> simulateUntilSafe(const Model& model, const Scenario& scenario,
                                            SimulationControl& control) {
  std::optional<Simulation> run = simulate(model, scenario, control);
  if (!run) return run;
  const int stop = firstSafeSample(run->history);
  if (stop == run->history.samples() - 1) return run;
  // The same run, ended at the first safe instant: its summary is the shortened run's.
  Scenario shortened = scenario;
  shortened.duration = stop * scenario.parameters.period;
  return simulate(model, shortened, control);
}

}  // namespace tipover
