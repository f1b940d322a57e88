// Runs the core's simulate() off the UI thread, so the window stays live while a scenario is
// simulated: start() hands copies of the model and the scenario to a worker object living on
// a QThread of its own; the worker simulates with its own buffers (simulate() makes them),
// reports progress and hands the Simulation back, each by a queued signal. cancel() sets the
// run's SimulationControl flag: the worker stops at its next poll, and a result already on
// its way is dropped. One run at a time: start() cancels a run still going.
#pragma once

#include <QObject>
#include <QString>
#include <QThread>
#include <memory>
#include <optional>

#include "tipover/core/model.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover::studio {

class SimulationWorker;

class SimulationRunner : public QObject {
  Q_OBJECT

 public:
  explicit SimulationRunner(QObject* parent = nullptr);
  ~SimulationRunner() override;  // cancels the run and waits for the worker's thread

  // `untilSafe`: the run ends at its first safe instant (simulateUntilSafe, auto-avoid).
  // `baseline`: a second scenario simulated after it (the teaching preset's run without
  // avoidance), handed back with it.
  void start(const Model& model, const Scenario& scenario, bool untilSafe = false,
             const std::optional<Scenario>& baseline = {});
  void cancel();
  [[nodiscard]] bool isRunning() const { return current_ != 0; }

 signals:
  void progressed(double fraction);  // 0 … 1, a few hundred times a run at most
  // The run's history (and the baseline's, or null); wall time of simulate() on the worker, ms.
  void finished(std::shared_ptr<tipover::Simulation> simulation,
                std::shared_ptr<tipover::Simulation> baseline, double milliseconds);
  void failed(const QString& problem);  // simulate() threw: the scenario does not fit the model

 private:
  void onProgressed(quint64 run, double fraction);
  void onFinished(quint64 run, std::shared_ptr<tipover::Simulation> simulation,
                  std::shared_ptr<tipover::Simulation> baseline, double milliseconds);
  void onFailed(quint64 run, const QString& problem);

  QThread thread_;
  SimulationWorker* worker_;
  std::shared_ptr<SimulationControl> control_;  // the current run's, shared with the worker
  quint64 current_ = 0;                         // the run whose results count; 0: none
  quint64 lastRun_ = 0;
};

}  // namespace tipover::studio
