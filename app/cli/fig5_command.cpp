#include "fig5_command.hpp"

#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>

#include "tipover/core/evaluate.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"

namespace tipover {
namespace {

// The radius of the wheel whose contact is polygon vertex `vertex`; 0 when the vertex is no
// wheel's (an explicit support polygon).
double vertexWheelRadius(const Model& model, std::size_t vertex) {
  for (const Wheel& wheel : model.wheels()) {
    if ((wheel.contact.head<2>() - model.polygon()[vertex]).norm() < 1e-9) return wheel.radius;
  }
  return 0.0;
}

}  // namespace

std::string fig5Csv(const Model& model, const std::vector<Fig5Run>& runs) {
  const std::size_t contacts = model.polygon().size(), n = model.joints().size();
  std::vector<double> radius(contacts);
  for (std::size_t j = 0; j < contacts; ++j) radius[j] = vertexWheelRadius(model, j);

  std::string csv = "t";
  const auto header = [&csv](const std::string& prefix, const char* name, std::size_t count) {
    for (std::size_t i = 1; i <= count; ++i) {
      csv += ',';
      csv += prefix;
      csv += name;
      csv += std::to_string(i);
    }
  };
  for (const Fig5Run& run : runs) {
    header(run.prefix, "drive_", contacts);
    header(run.prefix, "tau_", n);
    header(run.prefix, "q", n);
    header(run.prefix, "qd", n);
  }
  csv += "\n";
  const auto add = [&csv](double value) {
    csv += ',';
    csv += shortestNumber(value);
  };
  Workspace ws = makeWorkspace(model);
  const int samples = runs.empty() ? 0 : runs.front().simulation.history.samples();
  for (int k = 0; k < samples; ++k) {
    csv += shortestNumber(runs.front().simulation.history.time[static_cast<std::size_t>(k)]);
    for (const Fig5Run& run : runs) {
      const SimulationHistory& h = run.simulation.history;
      const Report& r =
          evaluate(model, run.scenario.parameters, recordedState(run.scenario, h, k), ws);
      // Drive torque: the longitudinal traction force (Eqs. 19–21, rolling resistance
      // included) shared by the wheels in proportion to their normal forces, times the radius.
      for (std::size_t j = 0; j < contacts; ++j) {
        const double share = r.normalForce > 0.0 ? r.supportForces[j] / r.normalForce : 0.0;
        add(radius[j] * r.tractionForce.x() * share);
      }
      for (std::size_t i = 0; i < n; ++i) add(r.jointTorque[i]);
      for (std::size_t i = 0; i < n; ++i) add(h.q(static_cast<Eigen::Index>(i), k));
      for (std::size_t i = 0; i < n; ++i) add(h.qd(static_cast<Eigen::Index>(i), k));
    }
    csv += "\n";
  }
  return csv;
}

std::string writeFig5(const Model& model, const PaperScenarioMaker& scenarioOf,
                      const std::string& path) {
  std::vector<Fig5Run> runs;
  for (const auto& [caseNumber, scheme, prefix] :
       {std::tuple{1, AvoidanceScheme::None, "case1_"},
        {2, AvoidanceScheme::None, "case2_scheme1_"},
        {2, AvoidanceScheme::ArmAdjustment, "case2_scheme2_"}}) {
    Scenario scenario = scenarioOf(caseNumber, scheme);
    Simulation simulation = simulate(model, scenario);
    runs.push_back({prefix, std::move(scenario), std::move(simulation)});
  }
  writeFileAtomically(path, fig5Csv(model, runs));
  return "wrote " + path + ": " + std::to_string(runs.front().simulation.history.samples()) +
         " rows\n";
}

}  // namespace tipover
