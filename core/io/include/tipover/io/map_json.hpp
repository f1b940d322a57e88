// Stability maps in and out (docs/map-spec.md): the spec file, the CSV of every cell, and the
// JSONL parts of a sharded run with the merge that joins them. nlohmann::json stays inside
// the .cpp files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/sweep.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/io/shard.hpp"

namespace tipover {

// The parameters a spec may sweep, in the order of docs/map-spec.md: the spec's name, its
// unit and label ("joint": the joint's name is the label; degrees, or m for a prismatic
// joint), and the factor from the unit to SI.
struct MapParameterInfo {
  std::string name;  // "payload_mass"
  SweepParameter parameter = SweepParameter::PayloadMass;
  std::string unit;   // "kg"
  std::string label;  // "payload mass"
  double toSi = 1.0;
};
[[nodiscard]] std::vector<MapParameterInfo> mapParameters();

// One axis as the user reads it: its parameter, unit and values in that unit.
struct MapAxisLayout {
  std::string parameter;  // the spec's name: "payload_mass", "joint", ...
  std::string joint;      // for "joint": the joint's name
  std::string unit;       // "kg", "deg", "m", "m/s", "m/s^2", "rad/s"
  std::string label;      // for a picture: "payload mass (kg)"
  std::string column;     // the CSV column: "payload_mass_kg"
  std::vector<double> values;
  double base = 0.0;  // the base state's value
};

// Everything the outputs need beside the cells: no model is needed to write them, so a merge
// of parts works anywhere.
struct MapLayout {
  std::string robot;  // the model's name
  std::vector<MapAxisLayout> axes;
  std::vector<std::string> axisNames;  // TOA12, ...
  std::vector<std::string> jointNames;
  std::vector<bool> jointRevolute;
  double tom1 = 0.0, tom2 = 0.0;  // N·m
  bool ik = false;                // tool axes: q per cell in the CSV
  bool margins = false;
  std::string fingerprint;  // 16 hex digits of the spec, base state and model
  [[nodiscard]] long cells() const;
};

struct MapSpec {
  SweepSpec sweep;
  MapLayout layout;
};

// A spec for `model` and its `parameters` (TOM_1 and TOM_2 for the outputs; named `robotName` in
// the outputs). Throws InputError naming `fileName` and the key: an unknown key or parameter, a
// joint the arm lacks, a parameter on two axes, an empty or reversed range, a step or count that is
// not positive, a range past a joint's limits or a negative payload, a base state that does not
// fit.
[[nodiscard]] MapSpec parseMapSpec(const Model& model, const Parameters& parameters,
                                   const std::string& robotName, const std::string& text,
                                   const std::string& fileName);

// Every cell as CSV: a header line, then one row per cell in cell order (docs/map-spec.md).
[[nodiscard]] std::string mapCsv(const MapLayout& layout, const SweepResult& result);

// A shard as JSON lines: a header with the layout, the fingerprint and the shard, then one
// line per cell.
[[nodiscard]] std::string mapPartJsonl(const MapLayout& layout, const Shard& shard,
                                       const SweepResult& result);

struct MergedMap {
  MapLayout layout;
  SweepResult result;
};
// The whole map from the parts' texts (`files` names them in messages). Throws InputError
// naming the file and the key when a part is malformed, belongs to another map (fingerprint),
// another shard count, repeats a shard, or when a shard is missing.
[[nodiscard]] MergedMap mergeMapParts(const std::vector<std::string>& texts,
                                      const std::vector<std::string>& files);

}  // namespace tipover
