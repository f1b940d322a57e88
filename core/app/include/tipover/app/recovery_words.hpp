// The recovery at "stop" (core/recovery.hpp) in words, for the CLI's `tipover suggest` and the
// GUI's avoidance panel: what it does, how long it takes and the TOM_max it reaches, or plainly
// that nothing within the limits prevents tipping, with the best that can be done.
#pragma once

#include <string>

#include "tipover/core/recovery.hpp"

namespace tipover {

struct RecoveryWords {
  // "TOM_max below TOM_1 after 0.12 s, at -24.310 N·m"; else "nothing within the limits
  // prevents tipping" (the best plan's TOM_max passes 0) or "… brings TOM_max below TOM_1",
  // then "; the best: TOM_max … N·m after … s, highest … N·m".
  std::string outcome;
  // "acceleration to [-0.500, 0.000, 0.000] m/s², m/s², rad/s² (50 % of the deceleration limit,
  // jerk-limited, stops at standstill)"
  std::string platform;
  // "[0.1000, …] rad/s towards least sigma (25 % of the rate limits)"
  std::string arm;
};

// Empty strings when the plan is not needed (the status is not stop).
[[nodiscard]] RecoveryWords recoveryWords(const RecoveryPlan& plan);

}  // namespace tipover
