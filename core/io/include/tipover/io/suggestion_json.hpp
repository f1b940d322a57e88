// `tipover suggest`'s JSON: a state as the state file has it (tipover eval reads it back) and
// a suggestion with its plan.
#pragma once

#include <string>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// A state as the state file spells it (json_io.hpp): q, qd, qdd, platform, slope_deg,
// heading_deg, payload, tool_wrench. Indented JSON text ending in a newline.
[[nodiscard]] std::string stateJson(const State& state);

// status, status_reason, action, reason, step_scale, the command (joint_rates_change,
// joint_rates, platform_velocity_change, platform_velocity), next_state and
// next_state_without (full states), predicted {sigma, tom_max} for both, and the horizon's
// {seconds, tom_max, sigma} for both. `ws` is the workspace suggestAvoidance filled.
[[nodiscard]] std::string suggestionJson(const Parameters& parameters, const AvoidanceWorkspace& ws);

}  // namespace tipover
