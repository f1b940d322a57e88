#include "tipover/app/verdicts.hpp"

#include <algorithm>
#include <string>

namespace tipover {
namespace {

VerdictLevel level(bool good) { return good ? VerdictLevel::Good : VerdictLevel::Bad; }

VerdictLevel statusLevel(TipOverStatus status) {
  switch (status) {
    case TipOverStatus::Safe:
      return VerdictLevel::Good;
    case TipOverStatus::Avoiding:
      return VerdictLevel::Caution;
    case TipOverStatus::Stop:
      return VerdictLevel::Bad;
  }
  return VerdictLevel::Bad;
}

}  // namespace

std::vector<CriterionVerdict> criteriaVerdicts(const Model& model, const Report& report) {
  const auto& inertia = model.platformInertiaAboutAxes();
  const bool platformHasInertia =
      std::any_of(inertia.begin(), inertia.end(), [](double i) { return i > 0; });
  const auto lifting = std::count_if(report.supportForces.begin(), report.supportForces.end(),
                                     [](double f) { return f < 0; });
  std::vector<CriterionVerdict> verdicts;
  verdicts.push_back({"tom_max", toString(report.status), statusLevel(report.status)});
  verdicts.push_back({"zmp", report.zmpMargin > 0 ? "inside the polygon" : "outside: tipping",
                      level(report.zmpMargin > 0)});
  verdicts.push_back({"force_angle", report.forceAngleMeasure > 0 ? "stable" : "unstable",
                      level(report.forceAngleMeasure > 0)});
  if (!platformHasInertia) {
    verdicts.push_back({"moment_height", "undefined: massless platform", VerdictLevel::Undefined});
  } else {
    verdicts.push_back({"moment_height", report.momentHeightMeasure > 0 ? "stable" : "unstable",
                        level(report.momentHeightMeasure > 0)});
  }
  verdicts.push_back({"support_forces",
                      lifting == 0 ? "all loaded" : std::to_string(lifting) + " lift(s)",
                      level(lifting == 0)});
  verdicts.push_back(
      {"traction", report.tractionOk ? "enough grip" : "lacking: stop", level(report.tractionOk)});
  return verdicts;
}

}  // namespace tipover
