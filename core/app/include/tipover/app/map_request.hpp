// A stability map asked for by its axes (the studio's Map panel): the spec `tipover map`
// reads (docs/map-spec.md), written as its JSON and read by the same reader, so that the
// checks, the units and the one-line messages are the CLI's.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"
#include "tipover/io/map_json.hpp"

namespace tipover {

struct MapAxisRequest {
  std::string parameter = "payload_mass";  // the spec's name (mapParameters())
  std::string joint;                       // for "joint": the joint's name
  double from = 0.0, to = 1.0;             // in the parameter's unit
  int count = 2;                           // values from `from` to `to`, both included
};

// The spec of a map over `axes` (one or two) around `base`. Throws InputError naming `where`
// and the key (axes[1].to: ...) for what the spec's reader refuses.
[[nodiscard]] MapSpec mapSpecFor(const Model& model, const Parameters& parameters,
                                 const std::string& robotName,
                                 const std::vector<MapAxisRequest>& axes, const State& base,
                                 const std::string& where);

// m: how close to the chosen height workspaceMapSpec puts the base state's tool.
inline constexpr double kHeightTolerance = 1e-9;

// The workspace map: TOM_max over the tool's positions x, y in frame R (count × count cells,
// ±extent m around O_R) at height z (frame R) with `payloadMass` kg, around `base`, whose
// joints are first moved by the position IK to put the tool at that height, from `base` or
// from a deterministic seed (reachHeight, docs/map-spec.md). Throws InputError naming `where`
// and `height` when no start reaches it.
[[nodiscard]] MapSpec workspaceMapSpec(const Model& model, const Parameters& parameters,
                                       const std::string& robotName, const State& base,
                                       double height, double payloadMass, double extent, int count,
                                       const std::string& where);

// The value of map axis `axis` in `state`, in the axis's unit (the layout's): where a state
// lies on the map.
[[nodiscard]] double mapAxisValue(const Model& model, const MapSpec& spec, std::size_t axis,
                                  const State& state);

}  // namespace tipover
