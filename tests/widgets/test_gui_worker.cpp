// Long work off the UI thread: while a 3 s scenario at 0.1 ms simulates on the document's
// worker, the event loop goes on (a 20 ms timer keeps firing, progress shows, the UI thread
// spends only a small share of the run's CPU time), and a run can be cancelled: its result
// never shows, the state shown stays and the window goes on working.
#include <QElapsedTimer>
#include <QFile>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <ctime>

#include "finish_run.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/timeline.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

// CPU seconds used so far by the calling thread, or by the whole process.
double cpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Case 4's task under scheme 3 for `seconds` at a 0.1 ms step: 10 000 periods a second,
// a fifth of a second of work or more on this machine for each second simulated (ten times
// that under the sanitizers).
QString writeLongScenario(const QTemporaryDir& dir, int seconds) {
  const QString path = dir.filePath("long.json");
  QFile file(path);
  file.open(QIODevice::WriteOnly);
  file.write(QString(R"({"name": "%1 s at 0.1 ms", "duration": %1, "time_step": 0.0001,
    "initial": {"q": {"joint_1": 0.2617993877991494, "joint_2": 1.5707963267948966,
                      "joint_3": -2.0943951023931953, "joint_5": 0.5235987755982988}},
    "platform": [{"start": 0, "velocity": [0.1, 0, 0]}], "arm": {"type": "hold"}, "scheme": 3,
    "avoidance": {"acceleration_limit": 2.0}})")
                 .arg(seconds)
                 .toUtf8());
  return path;
}

}  // namespace

class StudioWorkerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void theEventLoopRunsWhileTenSecondsSimulate() {
    QTemporaryDir dir;
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    QSignalSpy progress(document, &StudioDocument::simulationProgressed);
    auto* bar = window.findChild<SimulationProgress*>();
    QVERIFY(bar != nullptr);

    QElapsedTimer clock;
    clock.start();
    QVERIFY2(window.openScenario(writeLongScenario(dir, 3), true), qPrintable(window.lastError()));
    QVERIFY2(clock.elapsed() < 100,
             qPrintable(QString::number(clock.elapsed())));  // returns at once
    QVERIFY(document->isSimulating());
    QVERIFY(!bar->isHidden());

    // A 20 ms timer keeps firing while the run goes on.
    QTimer ticker;
    ticker.setInterval(20);
    int ticks = 0;
    int barValueMidRun = -1;
    connect(&ticker, &QTimer::timeout, this, [&] {
      if (!document->isSimulating()) return;
      ++ticks;
      if (bar->bar()->value() > 0 && bar->bar()->value() < 1000)
        barValueMidRun = bar->bar()->value();
    });
    // Whether the UI thread is free is read from CPU time, not from wall-clock gaps, which
    // measure how loaded the machine is: run on the UI thread, the simulation's CPU time
    // would be the UI thread's.
    const double uiStart = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
    const double processStart = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
    ticker.start();
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    ticker.stop();
    const double uiCpu = cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - uiStart;
    const double processCpu = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - processStart;

    QCOMPARE(document->playback()->samples(), 30001);
    QVERIFY(bar->isHidden());
    // The run lasted long enough to mean something, and the loop never waited a frame's worth.
    QVERIFY2(ticks >= 5, qPrintable(QString("%1 ticks in %2 ms").arg(ticks).arg(clock.elapsed())));
    QVERIFY2(uiCpu < 0.25 * processCpu,
             qPrintable(QString("the UI thread used %1 s of the run's %2 s of CPU time")
                            .arg(uiCpu)
                            .arg(processCpu)));
    QVERIFY(progress.count() >= 2);
    QVERIFY2(barValueMidRun > 0, "the progress bar moved while the run went on");
  }

  void aRunningSimulationCanBeCancelled() {
    QTemporaryDir dir;
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    document->setJointPosition(0, 0.3);
    const State shown = document->state();
    const double shownTomMax = document->report().tomMax;
    QSignalSpy progress(document, &StudioDocument::simulationProgressed);
    QSignalSpy finished(document, &StudioDocument::simulationFinished);

    QVERIFY(window.openScenario(writeLongScenario(dir, 10), true));
    QVERIFY(progress.wait(10000));  // it runs
    auto* bar = window.findChild<SimulationProgress*>();
    bar->cancelButton()->click();
    QVERIFY(!document->isSimulating());
    QVERIFY(bar->isHidden());
    // However long the worker takes to see the flag, nothing of the run shows.
    QTest::qWait(1500);
    QCOMPARE(finished.count(), 0);
    QVERIFY(document->playback() == nullptr);
    QVERIFY(sameState(document->state(), shown));
    QCOMPARE(document->report().tomMax, shownTomMax);

    // The window goes on: an edit evaluates, and a paper case runs and shows.
    document->setJointPosition(1, 1.2);
    QCOMPARE(document->state().q[1], 1.2);
    QVERIFY(document->report().tomMax != shownTomMax);
    QVERIFY(window.runScenario({3, AvoidanceScheme::ArmAdjustment, 0.0, {}}, true));
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    QCOMPARE(document->playback()->samples(), 2001);
    QCOMPARE(finished.count(), 1);
  }

  void aProblemTheSimulatorFindsComesBackAsAnError() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    document->setPlatformVelocity(Vec3(0.5, 0.0, 0.0));  // past the profile's 0.4 m/s
    const State shown = document->state();
    QSignalSpy failed(document, &StudioDocument::simulationFailed);
    ScenarioSource autoAvoid;
    autoAvoid.autoAvoidSeconds = 1.0;
    QVERIFY(window.runScenario(autoAvoid, true));  // found on the worker, not before
    QVERIFY(failed.wait(10000));
    QVERIFY(!document->isSimulating());
    QVERIFY2(window.lastError().contains("platform[0].velocity[0]"),
             qPrintable(window.lastError()));
    QVERIFY(window.lastError().contains("paper-wmm"));  // the file: the robot's URDF
    QVERIFY(document->playback() == nullptr);
    QVERIFY(sameState(document->state(), shown));
    QVERIFY(window.findChild<SimulationProgress*>()->isHidden());
  }
};

QTEST_MAIN(StudioWorkerTest)
#include "test_gui_worker.moc"
