// Tipover Studio's "a slider drag updates every view within one 60 Hz frame" (16.7 ms), on
// the offscreen platform (no display): one joint edit through the document (evaluate, the
// avoidance, the scene the 3D view draws, evaluated() to every panel), then every view brought
// up to date and painted at a laptop size: the polygon, the TOM bars, the σ history, the
// criteria table and the joint torques (QWidget::grab paints each). The 3D view's GL frame
// is not drawn here (Qt 6.4's offscreen platform cannot show a QOpenGLWidget): the window
// reports it on the status bar ("frame … ms") and tests/render draws it through OSMesa; its
// scene is built in the edit timed here. Run: build/bench/tipover-bench-studio.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QChartView>
#include <QPixmap>
#include <cmath>

#include "tipover/widgets/joint_torque_table.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace {

using tipover::studio::MainWindow;

// One slider step of joint 2 (as a drag gives them), each edit a new value.
void BM_SliderEditEveryView(benchmark::State& state) {
  MainWindow window;
  if (!window.openModel("paper-wmm", {}, true)) {
    state.SkipWithError("paper-wmm does not open");
    return;
  }
  const QList<QWidget*> views{static_cast<QWidget*>(window.polygonView()),
                              window.tomBars()->chartView(), window.sigmaHistory()->chartView(),
                              static_cast<QWidget*>(window.criteriaPanel()),
                              static_cast<QWidget*>(window.jointTorques())};
  for (QWidget* view : views) view->resize(420, 300);
  tipover::studio::StudioDocument* document = window.document();
  const double start = document->state().q[1];
  long step = 0;
  for (auto _ : state) {
    document->setJointPosition(1, start + 0.2 * std::sin(0.01 * static_cast<double>(++step)));
    window.tomBars()->refreshNow();
    window.sigmaHistory()->refreshNow();
    QCoreApplication::processEvents();
    for (QWidget* view : views) benchmark::DoNotOptimize(view->grab());
  }
  state.counters["core_us"] = document->evaluationMicroseconds();
}
BENCHMARK(BM_SliderEditEveryView)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same edit through the document alone (the core, the avoidance, the scene), the views
// connected but not painted: what the edit costs before any drawing.
void BM_SliderEditDocument(benchmark::State& state) {
  MainWindow window;
  if (!window.openModel("paper-wmm", {}, true)) {
    state.SkipWithError("paper-wmm does not open");
    return;
  }
  tipover::studio::StudioDocument* document = window.document();
  const double start = document->state().q[1];
  long step = 0;
  for (auto _ : state)
    document->setJointPosition(1, start + 0.2 * std::sin(0.01 * static_cast<double>(++step)));
}
BENCHMARK(BM_SliderEditDocument)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
