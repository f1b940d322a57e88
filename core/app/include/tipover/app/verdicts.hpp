// The criteria side by side: what each says of one report, decided once for the CLI report
// (`tipover eval`'s "verdicts") and the GUI's criteria table.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {

// In this order:
//   tom_max         Algorithm 1's status: safe (good), avoiding (caution), stop (bad)
//   zmp             inside the polygon (good) / outside: tipping (bad)
//   force_angle     stable / unstable
//   moment_height   stable / unstable, or undefined: massless platform (no platform inertia
//                   about any axis makes the measure meaningless)
//   support_forces  all loaded / N lift(s) (a contact whose normal force is negative)
//   traction        enough grip / lacking: stop
[[nodiscard]] std::vector<CriterionVerdict> criteriaVerdicts(const Model& model,
                                                             const Report& report);

// Throw InputError (OutOfRange) naming `input` and the quantity when a number a verdict is
// drawn from is not finite (an input too large or too small for double arithmetic): such a
// result is never shown as a verdict. The ZMP may be undefined (no normal load); it is not
// a verdict's number.
// The teaching view's banner: "TIPPING" once TOM_max passes 0 (Eqs. 30–31: the robot turns
// about its critical axis), else Algorithm 1's status in capitals: "SAFE", "AVOIDING", "STOP".
[[nodiscard]] std::string statusBanner(const Report& report);

void requireFiniteReport(const Report& report, const std::string& input);
void requireFiniteSummary(const SimulationSummary& summary, const std::string& input);
void requireFiniteSuggestion(const Suggestion& suggestion, const std::string& input);

}  // namespace tipover
