#include "tipover/app/map_request.hpp"

#include <cstdio>

#include "tipover/app/margin_words.hpp"
#include "tipover/core/position_ik.hpp"
#include "tipover/io/session_json.hpp"

namespace tipover {
namespace {

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// A JSON string of a name the spec takes as it is (joint names: letters, digits, _ - .).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The factor from the unit of `axis` (as the layout shows it) to SI.
double toSi(const MapSpec& spec, std::size_t axis) {
  for (const MapParameterInfo& info : mapParameters())
    if (info.name == spec.layout.axes[axis].parameter)
      return spec.layout.axes[axis].unit == "m" ? 1.0 : info.toSi;
  return 1.0;
}

}  // namespace

MapSpec mapSpecFor(const Model& model, const Parameters& parameters, const std::string& robotName,
                   const std::vector<MapAxisRequest>& axes, const State& base,
                   const std::string& where) {
  std::string text = "{\"base_state\": " + stateJson(base) + ", \"axes\": [";
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const MapAxisRequest& axis = axes[a];
    text += a > 0 ? ", " : "";
    text += "{\"parameter\": " + quoted(axis.parameter);
    if (!axis.joint.empty()) text += ", \"joint\": " + quoted(axis.joint);
    text += ", \"from\": " + number(axis.from) + ", \"to\": " + number(axis.to) +
            ", \"count\": " + std::to_string(axis.count) + "}";
  }
  return parseMapSpec(model, parameters, robotName, text + "]}", where);
}

MapSpec workspaceMapSpec(const Model& model, const Parameters& parameters,
                         const std::string& robotName, const State& base, double height,
                         double payloadMass, double extent, int count, const std::string& where) {
  State start = base;
  start.payload.mass = payloadMass;
  // The tool at the height: from `base`, else from a deterministic seed (reachHeight), to
  // 1 nm so that the cells, solved to 1 µm around the base state's tool height, lie at it.
  PositionIkWorkspace ik(model);
  PositionIkOptions options;
  options.tolerance = kHeightTolerance;
  options.ikJoints = parameters.ikJoints;
  if (!reachHeight(model, base.q, height, options, ik, start.q))
    throw InputError(ErrorKind::Structure, where, "height",
                     "the tool cannot reach z = " + compactNumber(height) + " m");
  const std::vector<MapAxisRequest> axes = {{"tool_x", "", -extent, extent, count},
                                            {"tool_y", "", -extent, extent, count}};
  return mapSpecFor(model, parameters, robotName, axes, start, where);
}

double mapAxisValue(const Model& model, const MapSpec& spec, std::size_t axis, const State& state) {
  PositionIkWorkspace ik(model);
  return sweepValue(model, spec.sweep.axes[axis], state, ik) / toSi(spec, axis);
}

}  // namespace tipover
