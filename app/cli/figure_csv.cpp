#include "figure_csv.hpp"

#include "tipover/io/csv.hpp"

namespace tipover {

std::string figureCsv(const Model& model, const std::vector<FigureRun>& runs, bool allColumns) {
  const int n = model.jointCount(), axes = model.axisCount();
  std::vector<CsvColumn> columns{{"t", runs.front().simulation.history.time, {}}};
  for (const FigureRun& run : runs) {
    const SimulationHistory& h = run.simulation.history;
    if (!allColumns) {
      columns.push_back({run.prefix, {h.tom.row(0).begin(), h.tom.row(0).end()}, {}});
      continue;
    }
    appendRowColumns(columns, run.prefix + "tom_", h.tom.topRows(axes));
    appendRowColumns(columns, run.prefix + "dtom_", h.deltaTom.topRows(axes));
    appendRowColumns(columns, run.prefix + "support_", h.supportForces.topRows(axes));
    appendRowColumns(columns, run.prefix + "q", h.q.topRows(n));
    appendRowColumns(columns, run.prefix + "qd", h.qd.topRows(n));
    columns.push_back({run.prefix + "sqrt_sigma", h.sqrtSigma, {}});
  }
  return csvText(columns);
}

}  // namespace tipover
