#include "tipover/app/verdicts.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>

namespace tipover {
namespace {

struct Quantity {
  const char* name;
  Eigen::Ref<const Eigen::VectorXd> values;
};

void requireFinite(std::initializer_list<Quantity> quantities, const std::string& input) {
  for (const Quantity& quantity : quantities) {
    if (!quantity.values.allFinite())
      throw InputError(ErrorKind::OutOfRange, input, "",
                       std::string("the evaluation gives a non-finite ") + quantity.name +
                           ": an input is too large or too small for the arithmetic");
  }
}

Eigen::Map<const Eigen::VectorXd> asVector(const std::vector<double>& values) {
  return {values.data(), static_cast<Eigen::Index>(values.size())};
}

Eigen::Matrix<double, 1, 1> scalar(double value) { return Eigen::Matrix<double, 1, 1>(value); }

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
  if (!report.zmp.allFinite()) {
    verdicts.push_back({"zmp", "undefined: no normal load on the ground", VerdictLevel::Undefined});
  } else {
    verdicts.push_back({"zmp", report.zmpMargin > 0 ? "inside the polygon" : "outside: tipping",
                        level(report.zmpMargin > 0)});
  }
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

void requireFiniteReport(const Report& r, const std::string& input) {
  requireFinite({{"mass", scalar(r.mass)},
                 {"COM", r.com},
                 {"base wrench", r.baseForce},
                 {"base wrench", r.baseMoment},
                 {"applied load", r.appliedForce},
                 {"applied load", r.appliedMoment},
                 {"TOM", asVector(r.tom)},
                 {"ΔTOM", asVector(r.deltaTom)},
                 {"sigma", scalar(r.sigma)},
                 {"support force", asVector(r.supportForces)},
                 {"joint torque", asVector(r.jointTorque)},
                 {"traction force", r.tractionForce},
                 {"normal force", scalar(r.normalForce)}},
                input);
}

void requireFiniteSummary(const SimulationSummary& s, const std::string& input) {
  requireFinite({{"tom_max", scalar(s.tomMax)},
                 {"max_abs_delta_tom", scalar(s.maxAbsDeltaTom)},
                 {"rms_sqrt_sigma", scalar(s.rmsSqrtSigma)},
                 {"mean_sqrt_sigma", scalar(s.meanSqrtSigma)},
                 {"max_tool_error", scalar(s.maxToolError)}},
                input);
}

void requireFiniteSuggestion(const Suggestion& s, const std::string& input) {
  requireFinite({{"tom_max", scalar(s.tomMax)},
                 {"sigma", scalar(s.sigma)},
                 {"joint rates", s.jointRates},
                 {"platform velocity change", s.platformVelocityChange}},
                input);
}

std::string statusBanner(const Report& report) {
  if (report.tomMax > 0.0) return "TIPPING";
  std::string word = toString(report.status);
  std::transform(word.begin(), word.end(), word.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return word;
}

}  // namespace tipover
