// The number of steps a scenario runs, shared by the simulator and validateScenario.
#pragma once

#include <cmath>

#include "tipover/core/simulate.hpp"

namespace tipover {

inline constexpr long kMaxSteps = 10'000'000;

// The steps a scenario runs; more than kMaxSteps + 1 (a number std::lround could overflow on)
// is returned as kMaxSteps + 1, which validateScenario refuses.
inline long stepCount(const Scenario& scenario) {
  const double steps = scenario.duration / scenario.parameters.period;
  return steps < static_cast<double>(kMaxSteps) ? std::lround(steps) : kMaxSteps + 1;
}

}  // namespace tipover
