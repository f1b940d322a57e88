// Simulation scenarios in (JSON, docs/scenario-format.md) and simulation results out (CSV,
// JSON summary), shared by the CLI and the GUI. nlohmann::json stays inside the .cpp files.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/io/csv.hpp"
#include "tipover/io/file_io.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {

// The "robot" key of a scenario file: which model it runs. Relative paths are resolved
// against the scenario file's folder; a model that is no file there is returned as written
// (a built-in model's name, or a path relative to the working directory).
struct ScenarioRobot {
  std::string model;    // empty when the file names no robot
  std::string profile;  // empty: the model's default profile
  std::vector<std::string> packagePaths;
};

// The "robot" key of a scenario, without the model. Throws InputError naming `fileName` and
// the key for malformed JSON or a malformed "robot".
[[nodiscard]] ScenarioRobot parseScenarioRobot(const std::string& text,
                                               const std::string& fileName);

// A scenario for `model`, its parameters `parameters` (the robot's) with what the file
// changes (time_step, scheme — 1 when not given —, avoidance, gains, margins,
// rolling_friction). Every key but "robot" is checked here: an unknown or repeated key, a
// wrong type or length, an unknown joint name, an unknown arm task or interpolation, a scheme
// other than 1–3, and anything validateScenario rejects all throw InputError naming
// `fileName` and the key.
[[nodiscard]] Scenario parseScenarioJson(const Model& model, const Parameters& parameters,
                                         const std::string& text, const std::string& fileName);

// One row per recorded instant, comma separated, with a header line of the column names
//   t, q1 … qn, qd1 … qn, v_x, v_y, w_z, tom_1 … tom_m, dtom_1 … dtom_m, sigma, sqrt_sigma,
//   support_1 … support_m, tau_1 … tau_n, status
// (n arm joints in the model's order, m polygon axes: tom_i is axis i − 1, from polygon vertex
// i − 1 to i; support_i the contact at vertex i − 1; tau_i joint i's torque or force). Units:
// s, rad or m, rad/s or m/s, m/s, m/s, rad/s, N·m, N·m, N²·m², N·m, N, N·m or N; status is safe,
// avoiding or stop. Numbers are written in the shortest form that reads back to the same double.
[[nodiscard]] std::string simulationCsv(const Model& model, const SimulationHistory& history);

// The summary as one indented JSON object: scenario, duration, steps, samples,
// max_abs_delta_tom, tom_max, rms_sqrt_sigma, mean_sqrt_sigma, stable, stop_requested,
// max_tool_error (tool paths only) and, when secondsPerStep >= 0, seconds_per_step.
[[nodiscard]] std::string simulationSummaryJson(const Scenario& scenario,
                                                const SimulationSummary& summary,
                                                double secondsPerStep);

// One row of `tipover paper table3`: the paper's numbers and ours.
struct Table3Comparison {
  PaperTable3Row paper;
  SimulationSummary ours;
};

// {"rows": [{"case", "scheme", "ours": {...}, "paper": {...}}], "x_R": {...}}, each side with
// max_abs_delta_tom, tom_max (ours: run maxima), rms_sqrt_sigma (N·m) and stable; ours also
// "end_of_run" (max_abs_delta_tom, tom_max, sqrt_sigma at the last sample); x_R the arm's
// fitted x position (m), marked as fitted. Indented, ending in a newline.
[[nodiscard]] std::string table3Json(const std::vector<Table3Comparison>& rows, double fittedArmX);

}  // namespace tipover
