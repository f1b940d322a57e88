// The limits every number and text read from a file is held to (docs/state-format.md,
// "Limits"): a value past them is refused with one line naming the file and the key, so that
// no result is computed from a number the arithmetic cannot carry.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>

namespace tipover::limits {

// Every number of a state, scenario, session, profile or map spec, in its unit (m, kg, s, N,
// N·m, rad/s, degrees): products of a few of them stay far from overflow.
inline constexpr double kMagnitude = 1e6;
// URDF: link masses (kg) and inertia components (kg·m²).
inline constexpr double kMass = 1e6;
inline constexpr double kInertia = 1e6;
// URDF: origins, sizes, radii, lengths (m) and mesh scales.
inline constexpr double kLength = 1e4;
// URDF: joint limits (rad or m), rates (rad/s or m/s), efforts (N·m or N), mimic factors.
inline constexpr double kJointValue = 1e6;
// URDF text: its size and how deep its elements may nest.
inline constexpr std::size_t kUrdfBytes = 16u << 20;
inline constexpr int kUrdfDepth = 100;

// A number as the messages show it: shortest round-trip text ("1e+30", "-0.1").
[[nodiscard]] inline std::string shown(double value) {
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, value);
  return std::string(text, end.ptr);
}

// Why `value` is not in [low, high] (empty when it is): "is not a finite number" or
// "1e+30 is above the limit 1e+06".
[[nodiscard]] inline std::string rangeProblem(double value, double low, double high) {
  if (!std::isfinite(value)) return "is not a finite number";
  if (value < low) return shown(value) + " is below the limit " + shown(low);
  if (value > high) return shown(value) + " is above the limit " + shown(high);
  return {};
}

// The byte offset of the first NUL in `text`, if any: such a file is not text.
[[nodiscard]] inline std::optional<std::size_t> nulByte(const std::string& text) {
  const std::size_t at = text.find('\0');
  return at == std::string::npos ? std::nullopt : std::optional<std::size_t>(at);
}

}  // namespace tipover::limits
