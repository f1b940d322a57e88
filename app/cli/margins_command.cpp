#include "margins_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "tipover/app/margin_words.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/io/margins_json.hpp"

namespace tipover {
namespace {

constexpr int kLabelWidth = 40;
constexpr int kCellWidth = 24;

std::string padded(std::string text, int width) {
  // Column widths count characters, not the bytes of "°" or "²".
  int characters = 0;
  for (const char c : text) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  text.append(static_cast<std::size_t>(std::max(1, width - characters)), ' ');
  return text;
}

// How a row shows its numbers: the change or the value, scaled, and what is left unreached.
struct Row {
  std::string label;
  bool showValue;      // the value ("up to +2.1"), else the change ("12.3 more")
  double scale;        // SI × scale = shown
  std::string beyond;  // shown when unbounded: "none up to 10000"
};

std::string cell(const Model& model, const Row& row, const Margin& margin) {
  switch (margin.status) {
    case MarginStatus::Bounded: {
      const double shown = (row.showValue ? margin.value : margin.change) * row.scale;
      std::string text = row.showValue && shown > 0.0 ? "+" : "";
      text += marginNumber(shown);
      text += " (" + model.axisName(margin.axis) + ")";
      return text;
    }
    case MarginStatus::Unbounded:
      return row.beyond;
    case MarginStatus::AlreadyPassed:
      return "passed";
    case MarginStatus::Undefined:
      return "-";
  }
  return "";
}

std::string line(const Model& model, const Row& row, const MarginSet& set) {
  std::string text = padded(row.label, kLabelWidth);
  for (const Margin& margin : set) text += padded(cell(model, row, margin), kCellWidth);
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text + "\n";
}

std::string header(const char* first) {
  std::string text = padded(first, kLabelWidth);
  for (const char* column : {"before avoidance", "before stop", "before tipping"})
    text += padded(column, kCellWidth);
  while (text.back() == ' ') text.pop_back();
  return text + "\n";
}

std::string quantityTable(const Model& model, const State& state, const MarginOptions& options,
                          const Margins& m) {
  const auto beyond = [](double range) { return std::string("none up to ") + marginNumber(range); };
  const double a = options.accelerationRange, w = options.yawRateRange;
  const Vec3 d = options.toolForceDirection.normalized();
  std::string direction = "(";  // += sidesteps a false -Wrestrict of GCC 12 on "(" + string
  direction +=
      compactNumber(d.x()) + ", " + compactNumber(d.y()) + ", " + compactNumber(d.z()) + ")";
  const bool reversing = state.platform.velocity.x() < 0.0;
  const char* forward =
      reversing ? "dv_x/dt +x, braking (m/s²)" : "dv_x/dt +x, accelerating (m/s²)";
  const char* backward =
      reversing ? "dv_x/dt -x, accelerating (m/s²)" : "dv_x/dt -x, braking (m/s²)";
  const std::string speed = marginNumber(state.platform.velocity.head<2>().norm());
  std::string text = header("");
  text += line(model, {"payload mass, kg more", false, 1.0, beyond(options.payloadRange)},
               m.payloadMass);
  for (std::size_t t = 1; t < model.tools().size(); ++t) {
    text += line(model,
                 {"payload mass at " + model.tools()[t].link + ", kg more", false, 1.0,
                  beyond(options.payloadRange)},
                 m.otherPayloadMass[t - 1]);
  }
  text += line(
      model,
      {"tool force along " + direction + ", N more", false, 1.0, beyond(options.toolForceRange)},
      m.toolForce);
  text += line(model, {forward, true, 1.0, beyond(a)}, m.accelerationForward);
  text += line(model, {backward, true, 1.0, beyond(a)}, m.accelerationBackward);
  text += line(model, {"dv_y/dt +y, left (m/s²)", true, 1.0, beyond(a)}, m.accelerationLeft);
  text += line(model, {"dv_y/dt -y, right (m/s²)", true, 1.0, beyond(a)}, m.accelerationRight);
  text += line(model, {"yaw rate left (rad/s)", true, 1.0, beyond(w)}, m.yawRateLeft);
  text += line(model, {"yaw rate right (rad/s)", true, 1.0, beyond(w)}, m.yawRateRight);
  const std::string anyRadius = "any radius";
  text += line(model, {"turning radius left at " + speed + " m/s (m)", false, 1.0, anyRadius},
               m.turningRadiusLeft);
  text += line(model, {"turning radius right at " + speed + " m/s (m)", false, 1.0, anyRadius},
               m.turningRadiusRight);
  text += line(model,
               {"slope at heading " + compactNumber(degrees(state.heading)) + "° (°)", true,
                degrees(1.0), "none up to 90"},
               m.slopeAtHeading);
  return text;
}

// Every 15° of the curve (all of it with --json), then the worst heading.
std::string slopeTable(const Model& model, const Margins& m) {
  std::string text = "\nSlope from flat ground by heading (°; heading 0 faces uphill):\n";
  text += header("heading");
  const Row row{"", true, degrees(1.0), "none up to 90"};
  const std::size_t count = m.slopeHeadings.size();
  const std::size_t step = count % 24 == 0 ? count / 24 : 1;
  for (std::size_t k = 0; k < count; k += step) {
    text +=
        line(model, {compactNumber(degrees(m.slopeHeadings[k])) + "°", true, row.scale, row.beyond},
             m.slopeByHeading[k]);
  }
  std::string worst = padded("worst heading", kLabelWidth);
  for (int k = 0; k < kMarginThresholdCount; ++k) {
    const Margin& margin = m.worstSlope[k];
    const std::string at = margin.status == MarginStatus::Bounded
                               ? " at " + compactNumber(degrees(m.worstHeading[k])) + "°"
                               : "";
    worst += padded(cell(model, row, margin) + at, kCellWidth);
  }
  while (worst.back() == ' ') worst.pop_back();
  return text + worst + "\n";
}

std::string marginsText(const Model& model, const State& state, const MarginOptions& options,
                        const Margins& m) {
  std::string text = "TOM_max " + marginNumber(m.tomMax) + " N·m on " +
                     model.axisName(m.tomMaxAxis) +
                     ". Avoidance starts at TOM_2 = " + marginNumber(m.thresholds[0]) +
                     " N·m, stop at TOM_1 = " + marginNumber(m.thresholds[1]) +
                     " N·m, tipping at 0.\n"
                     "How far each may change, all else held, before each (limiting axis):\n\n";
  text += quantityTable(model, state, options, m);
  text += slopeTable(model, m);
  return text;
}

}  // namespace

std::optional<Vec3> parseDirection(const std::string& text) {
  Vec3 direction;
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 3; ++k) {
    if (k > 0 && (at == end || *at++ != ',')) return std::nullopt;
    const auto [next, error] = std::from_chars(at, end, direction[k]);
    if (error != std::errc() || !std::isfinite(direction[k])) return std::nullopt;
    at = next;
  }
  if (at != end || direction.norm() == 0.0) return std::nullopt;
  return direction;
}

std::string marginsOutput(const Model& model, const Parameters& parameters, const State& state,
                          const std::optional<Vec3>& toolForceDirection, bool json) {
  MarginOptions options;
  if (toolForceDirection) options.toolForceDirection = *toolForceDirection;
  MarginWorkspace workspace = makeMarginWorkspace(model, options);
  const Margins& margins = computeMargins(model, parameters, state, options, workspace);
  return json ? marginsJson(model, options, margins) : marginsText(model, state, options, margins);
}

}  // namespace tipover
