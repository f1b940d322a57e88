#include "tipover/app/margin_words.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

// How one quantity's margins read: "up to +2.1 m/s²", "12.3 kg more".
struct Wording {
  std::string quantity;
  bool showValue = false;  // the quantity's value at the threshold, else the change
  std::string before;      // before the number: "up to ", "down to ", "at least "
  std::string unit;        // " kg", "°"
  std::string after;       // after the unit: " more"
  double scale = 1.0;      // SI × scale = shown
  std::string beyond;      // when unbounded: "none up to 10000 kg"
};

std::string phrase(const Model& model, const Wording& w, const Margin& margin, int threshold,
                   const std::string& where) {
  const std::string name = toString(static_cast<MarginThreshold>(threshold));
  switch (margin.status) {
    case MarginStatus::Bounded: {
      const double shown = (w.showValue ? margin.value : margin.change) * w.scale;
      const std::string sign = w.showValue && shown > 0.0 ? "+" : "";
      return w.before + sign + marginNumber(shown) + w.unit + w.after + where + " before " + name +
             " (" + model.axisName(margin.axis) + ")";
    }
    case MarginStatus::Unbounded:
      return "unbounded before " + name + " (" + w.beyond + ")";
    case MarginStatus::AlreadyPassed:
      return name + " already passed";
    case MarginStatus::Undefined:
      return "undefined before " + name;
  }
  return "";
}

// `where[t]`: said after threshold t's number (" at heading 175°"), or nothing.
MarginSentence sentence(const Model& model, const Wording& w, const MarginSet& set,
                        const std::array<std::string, kMarginThresholdCount>& where = {}) {
  MarginSentence s{w.quantity, "", false};
  if (std::all_of(set.begin(), set.end(),
                  [](const Margin& m) { return m.status == MarginStatus::Undefined; })) {
    s.text = "undefined at this state";
    return s;
  }
  for (int t = 0; t < kMarginThresholdCount; ++t) {
    const Margin& margin = set[static_cast<std::size_t>(t)];
    if (t > 0) s.text += "; ";
    s.text += phrase(model, w, margin, t, where[static_cast<std::size_t>(t)]);
    s.passed = s.passed || margin.status == MarginStatus::AlreadyPassed;
  }
  return s;
}

std::string none(double range, const std::string& unit) {
  return "none up to " + marginNumber(range) + unit;
}

// Each sentence's definition, in marginSentences' order; reversing swaps the x ones' names.
void nameTerms(std::vector<MarginSentence>& sentences, bool reversing) {
  constexpr std::array<Term, kMarginSentenceCount> terms{
      Term::MarginPayload,       Term::MarginToolForce, Term::MarginAcceleration,
      Term::MarginBraking,       Term::MarginLateral,   Term::MarginLateral,
      Term::MarginYawRate,       Term::MarginYawRate,   Term::MarginTurningRadius,
      Term::MarginTurningRadius, Term::MarginSlope,     Term::MarginWorstHeading};
  for (std::size_t k = 0; k < sentences.size() && k < terms.size(); ++k)
    sentences[k].term = terms[k];
  if (reversing) std::swap(sentences[2].term, sentences[3].term);
}

}  // namespace

std::string compactNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value == 0.0 ? 0.0 : value);
  return text;
}

std::string marginNumber(double value) {
  if (value == 0.0) return "0";
  const double magnitude = std::abs(value);
  const int digits = magnitude >= 100.0 ? 0 : magnitude >= 10.0 ? 1 : magnitude >= 1.0 ? 2 : 3;
  const int decimals = magnitude > 0.0 && magnitude < 0.01
                           ? std::min(8, 2 - static_cast<int>(std::floor(std::log10(magnitude))))
                           : digits;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::vector<MarginSentence> marginSentences(const Model& model, const State& state,
                                            const MarginOptions& options, const Margins& m) {
  const double a = options.accelerationRange, w = options.yawRateRange;
  const Vec3 d = options.toolForceDirection.normalized();
  const bool reversing = state.platform.velocity.x() < 0.0;
  const std::string speed = marginNumber(state.platform.velocity.head<2>().norm());
  std::string direction = "(";  // += sidesteps a false -Wrestrict of GCC 12 on "(" + string
  direction +=
      compactNumber(d.x()) + ", " + compactNumber(d.y()) + ", " + compactNumber(d.z()) + ")";
  const std::string ms2 = " m/s²", rads = " rad/s";
  std::vector<MarginSentence> s;
  s.push_back(sentence(
      model, {"Payload", false, "", " kg", " more", 1.0, none(options.payloadRange, " kg")},
      m.payloadMass));
  for (std::size_t t = 1; t < model.tools().size(); ++t) {
    s.push_back(sentence(model,
                         {"Payload at " + model.tools()[t].link, false, "", " kg", " more", 1.0,
                          none(options.payloadRange, " kg")},
                         m.otherPayloadMass[t - 1]));
  }
  s.push_back(sentence(model,
                       {"Tool force along " + direction, false, "", " N", " more", 1.0,
                        none(options.toolForceRange, " N")},
                       m.toolForce));
  s.push_back(sentence(model,
                       {reversing ? "Braking (dv_x/dt)" : "Accelerating (dv_x/dt)", true, "up to ",
                        ms2, "", 1.0, none(a, ms2)},
                       m.accelerationForward));
  s.push_back(sentence(model,
                       {reversing ? "Accelerating (dv_x/dt)" : "Braking (dv_x/dt)", true,
                        "down to ", ms2, "", 1.0, none(a, ms2)},
                       m.accelerationBackward));
  s.push_back(sentence(model,
                       {"Accelerating left (dv_y/dt)", true, "up to ", ms2, "", 1.0, none(a, ms2)},
                       m.accelerationLeft));
  s.push_back(sentence(
      model, {"Accelerating right (dv_y/dt)", true, "down to ", ms2, "", 1.0, none(a, ms2)},
      m.accelerationRight));
  s.push_back(sentence(model, {"Yaw rate left", true, "up to ", rads, "", 1.0, none(w, rads)},
                       m.yawRateLeft));
  s.push_back(sentence(model, {"Yaw rate right", true, "down to ", rads, "", 1.0, none(w, rads)},
                       m.yawRateRight));
  const std::string radius = "Turning radius at " + speed + " m/s, ";
  s.push_back(sentence(model, {radius + "left", false, "at least ", " m", "", 1.0, "any radius"},
                       m.turningRadiusLeft));
  s.push_back(sentence(model, {radius + "right", false, "at least ", " m", "", 1.0, "any radius"},
                       m.turningRadiusRight));
  const double deg = degrees(1.0);
  s.push_back(sentence(model,
                       {"Slope at heading " + compactNumber(degrees(state.heading)) + "°", true,
                        "up to ", "°", "", deg, "none up to 90°"},
                       m.slopeAtHeading));
  std::array<std::string, kMarginThresholdCount> where;
  for (int t = 0; t < kMarginThresholdCount; ++t)
    where[static_cast<std::size_t>(t)] =
        " at heading " +
        compactNumber(std::round(degrees(m.worstHeading[static_cast<std::size_t>(t)]) * 10.0) /
                      10.0) +
        "°";
  s.push_back(sentence(model,
                       {"Worst heading, slope from flat", true, "", "°", "", deg, "none up to 90°"},
                       m.worstSlope, where));
  nameTerms(s, reversing);
  return s;
}

std::string marginsHeadline(const Model& model, const Margins& m) {
  return "TOM_max " + marginNumber(m.tomMax) + " N·m on " + model.axisName(m.tomMaxAxis) +
         "; avoidance at TOM_2 = " + marginNumber(m.thresholds[0]) +
         " N·m, stop at TOM_1 = " + marginNumber(m.thresholds[1]) + " N·m, tipping at 0";
}

}  // namespace tipover
