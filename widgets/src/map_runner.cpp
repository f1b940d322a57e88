#include "tipover/widgets/map_runner.hpp"

#include <QElapsedTimer>
#include <algorithm>
#include <exception>

namespace tipover::studio {

namespace {
constexpr long kBlockCells = 400;  // about this many cells per block handed back
}

// Lives on the runner's thread; run() blocks that thread's event loop for one map.
class MapWorker : public QObject {
  Q_OBJECT

 public:
  void run(quint64 id, const Model& model, const Parameters& parameters, const SweepSpec& spec,
           RunControl& control) {
    QElapsedTimer timer;
    timer.start();
    try {
      const long cells = cellCount(spec), line = lineLength(spec);
      const long block = std::max(1L, kBlockCells / line) * line;  // whole lines
      for (long first = 0; first < cells; first += block) {
        auto result = std::make_shared<SweepResult>(makeSweepResult(
            model.jointCount(), spec.margins, first, std::min(block, cells - first)));
        if (!runSweep(model, parameters, spec, 0, *result, &control)) return;  // cancelled
        emit blockDone(id, std::move(result));
        emit progressed(id, std::min(cells, first + block), cells);
      }
      emit finished(id, static_cast<double>(timer.nsecsElapsed()) / 1e6);
    } catch (const std::exception& error) {
      emit failed(id, QString::fromStdString(error.what()));
    }
  }

 signals:
  void blockDone(quint64 id, std::shared_ptr<const tipover::SweepResult> block);
  void progressed(quint64 id, long done, long total);
  void finished(quint64 id, double milliseconds);
  void failed(quint64 id, const QString& problem);
};

MapRunner::MapRunner(QObject* parent) : QObject(parent), worker_(new MapWorker) {
  thread_.setObjectName("tipover map");
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &MapWorker::blockDone, this,
          [this](quint64 run, std::shared_ptr<const SweepResult> block) {
            if (run == current_) emit blockDone(std::move(block));
          });
  connect(worker_, &MapWorker::progressed, this, [this](quint64 run, long done, long total) {
    if (run == current_) emit progressed(done, total);
  });
  connect(worker_, &MapWorker::finished, this, [this](quint64 run, double milliseconds) {
    if (run != current_) return;  // cancelled or superseded
    current_ = 0;
    control_.reset();
    emit finished(milliseconds);
  });
  connect(worker_, &MapWorker::failed, this, [this](quint64 run, const QString& problem) {
    if (run != current_) return;
    current_ = 0;
    control_.reset();
    emit failed(problem);
  });
  thread_.start();
}

MapRunner::~MapRunner() {
  cancel();
  thread_.quit();
  thread_.wait();
}

void MapRunner::start(const Model& model, const Parameters& parameters, const SweepSpec& spec) {
  cancel();
  current_ = ++lastRun_;
  control_ = std::make_shared<RunControl>();
  // The worker's own copies: the document may change or drop its model while the map runs.
  struct Job {
    Model model;
    Parameters parameters;
    SweepSpec spec;
  };
  auto job = std::make_shared<Job>(Job{model, parameters, spec});
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, id = current_, job, control = control_] {
        worker->run(id, job->model, job->parameters, job->spec, *control);
      },
      Qt::QueuedConnection);
}

void MapRunner::cancel() {
  if (control_) control_->cancelRequested = true;
  control_.reset();
  current_ = 0;
}

}  // namespace tipover::studio

#include "map_runner.moc"
