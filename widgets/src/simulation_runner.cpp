#include "tipover/widgets/simulation_runner.hpp"

#include <QElapsedTimer>
#include <algorithm>
#include <exception>

#include "tipover/app/auto_avoid.hpp"

namespace tipover::studio {

namespace {
constexpr long kProgressReports = 200;  // polls for cancellation and progress per run
}

// Lives on the runner's thread; run() blocks that thread's event loop for one simulation.
class SimulationWorker : public QObject {
  Q_OBJECT

 public:
  void run(quint64 id, const Model& model, const Scenario& scenario, bool untilSafe,
           const std::optional<Scenario>& baseline, SimulationControl& control) {
    const long steps = std::lround(scenario.duration / scenario.parameters.period) + 1;
    control.progressInterval = std::max(1L, steps / kProgressReports);
    control.progress = [this, id](long done, long total) {
      emit progressed(id, static_cast<double>(done) / static_cast<double>(total));
    };
    QElapsedTimer timer;
    timer.start();
    try {
      std::optional<Simulation> simulation = untilSafe ? simulateUntilSafe(model, scenario, control)
                                                       : simulate(model, scenario, control);
      if (!simulation) return;  // cancelled: the runner has moved on
      std::shared_ptr<Simulation> second;
      if (baseline) {
        std::optional<Simulation> without = simulate(model, *baseline, control);
        if (!without) return;
        second = std::make_shared<Simulation>(std::move(*without));
      }
      emit finished(id, std::make_shared<Simulation>(std::move(*simulation)), second,
                    static_cast<double>(timer.nsecsElapsed()) / 1e6);
    } catch (const std::exception& error) {
      emit failed(id, QString::fromStdString(error.what()));
    }
  }

 signals:
  void progressed(quint64 id, double fraction);
  void finished(quint64 id, std::shared_ptr<tipover::Simulation> simulation,
                std::shared_ptr<tipover::Simulation> baseline, double milliseconds);
  void failed(quint64 id, const QString& problem);
};

SimulationRunner::SimulationRunner(QObject* parent)
    : QObject(parent), worker_(new SimulationWorker) {
  thread_.setObjectName("tipover simulation");
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SimulationWorker::progressed, this, &SimulationRunner::onProgressed);
  connect(worker_, &SimulationWorker::finished, this, &SimulationRunner::onFinished);
  connect(worker_, &SimulationWorker::failed, this, &SimulationRunner::onFailed);
  thread_.start();
}

SimulationRunner::~SimulationRunner() {
  cancel();
  thread_.quit();
  thread_.wait();
}

void SimulationRunner::start(const Model& model, const Scenario& scenario, bool untilSafe,
                             const std::optional<Scenario>& baseline) {
  cancel();
  current_ = ++lastRun_;
  control_ = std::make_shared<SimulationControl>();
  // The worker's own copies: the document may change or drop its model while the run goes on.
  struct Job {
    Model model;
    Scenario scenario;
    std::optional<Scenario> baseline;
  };
  auto job = std::make_shared<Job>(Job{model, scenario, baseline});
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, id = current_, job, untilSafe, control = control_] {
        worker->run(id, job->model, job->scenario, untilSafe, job->baseline, *control);
      },
      Qt::QueuedConnection);
}

void SimulationRunner::cancel() {
  if (control_) control_->cancelRequested = true;
  control_.reset();
  current_ = 0;
}

void SimulationRunner::onProgressed(quint64 run, double fraction) {
  if (run == current_) emit progressed(fraction);
}

void SimulationRunner::onFinished(quint64 run, std::shared_ptr<Simulation> simulation,
                                  std::shared_ptr<Simulation> baseline, double milliseconds) {
  if (run != current_) return;  // cancelled or superseded
  current_ = 0;
  control_.reset();
  emit finished(std::move(simulation), std::move(baseline), milliseconds);
}

void SimulationRunner::onFailed(quint64 run, const QString& problem) {
  if (run != current_) return;
  current_ = 0;
  control_.reset();
  emit failed(problem);
}

}  // namespace tipover::studio

#include "simulation_runner.moc"
