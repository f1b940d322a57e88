// Runs a stability map (core runSweep) off the UI thread, as SimulationRunner runs a
// simulation: start() hands copies of the model, parameters and spec to a worker object on a
// QThread of its own, which computes the map in blocks of whole lines (each block on every
// core, with the sweep's own workspaces) and hands each block back by a queued signal as it
// is done, so that the view fills as it goes. A block's cells are the cells of the whole map
// (a cell depends only on the spec and its index). cancel() stops the run at its next cell;
// blocks already on their way are dropped. One run at a time: start() cancels a run going on.
#pragma once

#include <QObject>
#include <QString>
#include <QThread>
#include <memory>

#include "tipover/core/model.hpp"
#include "tipover/core/parallel.hpp"
#include "tipover/core/sweep.hpp"

namespace tipover::studio {

class MapWorker;

class MapRunner : public QObject {
  Q_OBJECT

 public:
  explicit MapRunner(QObject* parent = nullptr);
  ~MapRunner() override;  // cancels the run and waits for the worker's thread

  void start(const Model& model, const Parameters& parameters, const SweepSpec& spec);
  void cancel();
  [[nodiscard]] bool isRunning() const { return current_ != 0; }

 signals:
  void blockDone(std::shared_ptr<const tipover::SweepResult> block);
  void progressed(long done, long total);  // cells
  void finished(double milliseconds);      // every block is done; wall time on the worker
  void failed(const QString& problem);

 private:
  QThread thread_;
  MapWorker* worker_;
  std::shared_ptr<RunControl> control_;  // the current run's, shared with the worker
  quint64 current_ = 0;                  // the run whose results count; 0: none
  quint64 lastRun_ = 0;
};

}  // namespace tipover::studio
