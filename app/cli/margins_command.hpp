// `tipover margins`: how far payload, tool force, platform acceleration, yaw rate and slope may
// change before avoidance, stop and tipping (tipover/core/margins.hpp), as a table or JSON.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

inline constexpr std::string_view kMarginsUsage =
    "Usage: tipover margins --model PATH|NAME [--profile PATH] [--package-path DIR]...\n"
    "                       [--base-plate[=WxD]] --state FILE|-|initial\n"
    "                       [--tool-force-direction x,y,z] [--json]\n";
inline constexpr std::string_view kMarginsHelp =
    "\n"
    "For the state in FILE ('-': standard input), how far each quantity may change, all else\n"
    "held, before TOM_max reaches TOM_2 (avoidance starts), TOM_1 (stop) and 0 (tipping), and\n"
    "the axis that limits it: payload mass added at the payload's COM; a tool force along a\n"
    "direction; the platform's acceleration forward, backward (braking), left and right; the\n"
    "yaw rate both ways; the smallest turning radius at the current speed; the slope at the\n"
    "current heading, for every heading (every 5 deg, from flat ground) and at the worst one.\n"
    "Every margin is exact (docs/theory.md, \"Margins in the user's units\"); one not reached\n"
    "within its search range (payload 10000 kg, force 100000 N, acceleration 100 m/s², yaw\n"
    "rate 100 rad/s, slope 90 deg) is reported as such, never as a number. The state file is\n"
    "the one of 'tipover eval' (see 'tipover eval --help').\n"
    "\n"
    "Options:\n";
inline constexpr std::string_view kMarginsOptions =
    "  --state FILE|-|initial  the state file, '-' for standard input, or 'initial' (as\n"
    "                       in eval)\n"
    "  --tool-force-direction x,y,z\n"
    "                       the direction of the added tool force, frame M: the force the\n"
    "                       environment applies to the tool (default 0,0,-1: pulling down)\n"
    "  --json               print one JSON object instead of the table\n"
    "  -h, --help           show this help\n";

// "x,y,z": three finite numbers, not all zero; nothing otherwise.
[[nodiscard]] std::optional<Vec3> parseDirection(const std::string& text);

// The margins of `state` against `parameters`' margins, as the table or (json) one JSON object.
[[nodiscard]] std::string marginsOutput(const Model& model, const Parameters& parameters,
                                        const State& state,
                                        const std::optional<Vec3>& toolForceDirection, bool json);

}  // namespace tipover
