#include "tipover/io/margins_json.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "readable_json.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

// How one quantity is named in a reason, and the unit and scale of its numbers.
struct Quantity {
  std::string searched;  // what was searched: "added payload mass up to 10000 kg"
  const char* unit;      // of change and value: "kg"
  double scale;          // SI value × scale = the number written
  const char* start;     // where the change starts, for a passed threshold: "in this state"
};

std::string upTo(const char* what, double range, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, " up to %.10g ", range);  // 100000, not 1e+05
  return what + (text + std::string(unit));
}

std::string thresholdName(int k) { return k == 0 ? "TOM_2" : k == 1 ? "TOM_1" : "0 N·m"; }

std::string reason(const Quantity& quantity, MarginStatus status, int k) {
  switch (status) {
    case MarginStatus::Unbounded:
      return "no " + quantity.searched + " brings TOM_max to " + thresholdName(k);
    case MarginStatus::AlreadyPassed:
      return "TOM_max is already at or past " + thresholdName(k) + " " + quantity.start;
    case MarginStatus::Undefined:
      return "at zero speed every turn is on the spot";
    case MarginStatus::Bounded:
      break;
  }
  return "";
}

Json marginJson(const Model& model, const Quantity& quantity, const Margin& margin, int k) {
  if (margin.status != MarginStatus::Bounded) {
    return {{"status", toString(margin.status)},
            {"change", nullptr},
            {"value", nullptr},
            {"axis", nullptr},
            {"axis_name", nullptr},
            {"reason", reason(quantity, margin.status, k)}};
  }
  return {{"status", toString(margin.status)},
          {"change", margin.change * quantity.scale},
          {"value", margin.value * quantity.scale},
          {"axis", margin.axis},
          {"axis_name", model.axisName(margin.axis)}};
}

Json setJson(const Model& model, const Quantity& quantity, const MarginSet& set) {
  Json result = {{"unit", quantity.unit}};
  for (int k = 0; k < kMarginThresholdCount; ++k)
    result[toString(static_cast<MarginThreshold>(k))] = marginJson(model, quantity, set[k], k);
  return result;
}

// The curve as parallel arrays per threshold; a sample that is not bounded is null.
Json slopeCurveJson(const Model& model, const Margins& margins) {
  Json headings = Json::array();
  for (const double heading : margins.slopeHeadings) headings.push_back(degrees(heading));
  Json result = {{"heading_deg", headings}};
  for (int k = 0; k < kMarginThresholdCount; ++k) {
    Json status = Json::array(), slope = Json::array(), axis = Json::array();
    for (const MarginSet& set : margins.slopeByHeading) {
      const Margin& margin = set[k];
      const bool bounded = margin.status == MarginStatus::Bounded;
      status.push_back(toString(margin.status));
      slope.push_back(bounded ? Json(degrees(margin.value)) : Json(nullptr));
      axis.push_back(bounded ? Json(model.axisName(margin.axis)) : Json(nullptr));
    }
    result[toString(static_cast<MarginThreshold>(k))] = {
        {"status", status}, {"slope_deg", slope}, {"axis_name", axis}};
  }
  return result;
}

}  // namespace

std::string marginsJson(const Model& model, const MarginOptions& options, const Margins& margins) {
  const char* here = "in this state";
  const Quantity payload{upTo("added payload mass", options.payloadRange, "kg"), "kg", 1.0, here};
  const Quantity force{upTo("added tool force", options.toolForceRange, "N"), "N", 1.0, here};
  const Quantity acceleration{upTo("change of acceleration", options.accelerationRange, "m/s²"),
                              "m/s²", 1.0, here};
  const Quantity yaw{upTo("change of yaw rate", options.yawRateRange, "rad/s"), "rad/s", 1.0, here};
  const Quantity radius{upTo("yaw rate", options.yawRateRange, "rad/s") + " at this speed", "m",
                        1.0, "driving straight at this speed"};
  const Quantity slopeHere{"steepening up to 90°", "°", degrees(1.0), here};
  const Quantity slope{"slope up to 90°", "°", degrees(1.0), "on flat ground"};

  Json axisNames = Json::array();
  for (int i = 0; i < model.axisCount(); ++i) axisNames.push_back(model.axisName(i));
  Json worst = setJson(model, slope, margins.worstSlope);
  for (int k = 0; k < kMarginThresholdCount; ++k) {
    Json& entry = worst[toString(static_cast<MarginThreshold>(k))];
    entry["heading_deg"] = margins.worstSlope[k].status == MarginStatus::Bounded
                               ? Json(degrees(margins.worstHeading[k]))
                               : Json(nullptr);
  }
  const Vec3 direction = options.toolForceDirection.normalized();
  Json result = {
      {"tom_max", margins.tomMax},
      {"tom_max_axis", margins.tomMaxAxis},
      {"axis_names", axisNames},
      {"thresholds",
       {{"avoidance", margins.thresholds[0]},
        {"stop", margins.thresholds[1]},
        {"tipping", margins.thresholds[2]}}},
      {"tool_force_direction", {direction.x(), direction.y(), direction.z()}},
      {"payload_mass", setJson(model, payload, margins.payloadMass)},
      {"tool_force", setJson(model, force, margins.toolForce)},
      {"acceleration_forward", setJson(model, acceleration, margins.accelerationForward)},
      {"acceleration_backward", setJson(model, acceleration, margins.accelerationBackward)},
      {"acceleration_left", setJson(model, acceleration, margins.accelerationLeft)},
      {"acceleration_right", setJson(model, acceleration, margins.accelerationRight)},
      {"yaw_rate_left", setJson(model, yaw, margins.yawRateLeft)},
      {"yaw_rate_right", setJson(model, yaw, margins.yawRateRight)},
      {"turning_radius_left", setJson(model, radius, margins.turningRadiusLeft)},
      {"turning_radius_right", setJson(model, radius, margins.turningRadiusRight)},
      {"slope_at_heading", setJson(model, slopeHere, margins.slopeAtHeading)},
      {"slope_by_heading", slopeCurveJson(model, margins)},
      {"worst_slope", worst},
  };
  // Several tools: the payload margin at each, keyed by tool link (the first is payload_mass).
  for (std::size_t t = 1; t < model.tools().size(); ++t) {
    result["payload_mass_at"][model.tools()[t].link] =
        setJson(model, payload, margins.otherPayloadMass[t - 1]);
  }
  return readableJson(result);
}

}  // namespace tipover
