// `tipover suggest`'s JSON: a suggestion with its plan; its states as the state file has
// them (tipover eval reads them back).
#pragma once

#include <string>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/recovery.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// status, status_reason, action, reason, step_scale, the command (joint_rates_change,
// joint_rates, platform_velocity_change, platform_velocity), next_state and
// next_state_without (full states), predicted {sigma, tom_max} for both, and the horizon's
// {seconds, tom_max, sigma} for both. `ws` is the workspace suggestAvoidance filled. At stop
// (recovery.needed) also "recovery": reaches_safe, time, tom_max, peak_tom_max, the
// deceleration (fraction, target_acceleration), the arm (fraction, joint_rates) and `reached`,
// the predicted state at that time (a state file).
[[nodiscard]] std::string suggestionJson(const Parameters& parameters, const AvoidanceWorkspace& ws,
                                         const RecoveryPlan& recovery, const State& reached);

}  // namespace tipover
