// The margins of a state (core/margins.hpp) in words and the user's units, for the GUI's
// Margins panel: one sentence per quantity, every threshold with its limiting axis, an
// unbounded margin said as such with the range searched. The CLI's table uses the same
// numbers (marginNumber).
#pragma once

#include <string>
#include <vector>

#include "tipover/app/definitions.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// A number with three significant digits or more, without an exponent: 12.3, 0.0421, 31000.
[[nodiscard]] std::string marginNumber(double value);

// A heading or a direction's component as short as it is: 15, 7.5, -1.
[[nodiscard]] std::string compactNumber(double value);

inline constexpr int kMarginSentenceCount = 12;

struct MarginSentence {
  std::string quantity;  // "Payload", "Braking", "Slope at heading 30°", ...
  // "12.3 kg more before avoidance (TOA12); 20.1 kg more before stop (TOA12); unbounded before
  // tipping (none up to 10000 kg)"
  std::string text;
  bool passed = false;              // a threshold is already passed
  Term term = Term::MarginPayload;  // its definition, for a tooltip
};

// In this order (kMarginSentenceCount of them): payload, tool force, accelerating, braking, left
// and right acceleration, yaw rate left and right, turning radius left and right, slope at the
// heading, worst heading.
[[nodiscard]] std::vector<MarginSentence> marginSentences(const Model& model, const State& state,
                                                          const MarginOptions& options,
                                                          const Margins& margins);

// "TOM_max −413 N·m on TOA12; avoidance at TOM_2 = −600 N·m, stop at TOM_1 = −300 N·m".
[[nodiscard]] std::string marginsHeadline(const Model& model, const Margins& margins);

}  // namespace tipover
