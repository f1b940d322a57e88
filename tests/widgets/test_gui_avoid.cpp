// The avoidance panel on the real window (issue 9, Done-when 3): "apply one step" sets the
// state whose numbers the panel predicted, checked by evaluating the document's state with a
// core of our own; at "stop" it applies the recovery's first period and TOM_max falls; and
// auto-avoid runs the simulator and stops, never turning, tilting or unloading the robot and
// never reversing the platform through standstill.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "finish_run.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/widgets/avoidance_panel.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/timeline.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

constexpr double kPi = 3.14159265358979323846;
const QString kNearTipping = QStringLiteral(TIPOVER_SESSIONS_DIR "/paper-wmm-near-tipping.json");

// The core's report for `state` on the paper robot, with the document's parameters.
Report coreReport(const Parameters& parameters, const State& state) {
  const LoadedRobot robot = loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}});
  Workspace ws = makeWorkspace(robot.model);
  return evaluate(robot.model, parameters, state, ws);
}

// The panel's "suggested / expected" TOM_max as displayed (two decimals) and as its value.
struct Shown {
  double text = 0.0;
  double value = 0.0;
};
Shown expectedTomMaxShown(const AvoidancePanel& panel) {
  const QAbstractItemModel* rows = panel.table()->model();
  for (int r = 0; r < rows->rowCount(); ++r) {
    if (!rows->index(r, 0).data().toString().startsWith("TOM_max")) continue;
    const QModelIndex next = rows->index(r, 2);
    return {next.data().toString().toDouble(), next.data(kValueRole).toDouble()};
  }
  return {NAN, NAN};
}

// The number after "→" in the step label: TOM_max after the step, as displayed.
double stepTomMaxShown(const AvoidancePanel& panel) {
  const QString text = panel.stepLabel()->text();
  const qsizetype arrow = text.indexOf(QStringLiteral("→"));
  return text.mid(arrow + 1).trimmed().section(' ', 0, 0).toDouble();
}

}  // namespace

class GuiAvoid : public QObject {
  Q_OBJECT

 private slots:
  void applyOneStepOnTheNearTippingSessionGivesWhatThePanelPredicted() {
    MainWindow window;
    QVERIFY2(window.openSession(kNearTipping, true), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    AvoidancePanel* panel = window.avoidancePanel();
    const double before = document->report().tomMax;
    QCOMPARE(document->suggestion().status, TipOverStatus::Avoiding);
    QVERIFY(panel->stepButton()->isEnabled());
    const Shown predicted = expectedTomMaxShown(*panel);
    const double stepShown = stepTomMaxShown(*panel);
    panel->stepButton()->click();
    const Report after = coreReport(document->parameters(), document->state());
    // To the panel's rounding (two decimals), and to the value behind the text.
    QVERIFY2(std::abs(after.tomMax - predicted.text) <= 0.005 + 1e-12,
             qPrintable(QString("%1 vs %2").arg(after.tomMax).arg(predicted.text)));
    QVERIFY(std::abs(after.tomMax - stepShown) <= 0.005 + 1e-12);
    QVERIFY(std::abs(after.tomMax - predicted.value) <= 1e-9 * std::abs(before));
    QVERIFY2(after.tomMax < before, qPrintable(QString("%1 → %2").arg(before).arg(after.tomMax)));
    // The state now carries the commanded rates: the arm moves (the issue: rates left at 0).
    QVERIFY(document->state().qd.norm() > 0.0);
    // Undo restores the session's state.
    document->undoStack()->undo();
    QCOMPARE(document->report().tomMax, before);
  }

  void atStopApplyOneStepFollowsTheRecoveryAndLowersTomMax() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    AvoidancePanel* panel = window.avoidancePanel();
    // 20 kg at the tool, a 15° slope, braking at 1 m/s² (the "stop" state).
    State state = document->state();
    state.q << 0.0, kPi / 2, -0.2, 0.0, 0.3, 0.0;
    state.payload.mass = 20.0;
    state.slope = 15.0 * kPi / 180.0;
    state.heading = kPi;  // facing downhill
    state.platform.velocity = Vec3(0.3, 0.0, 0.0);
    state.platform.acceleration = Vec3(-1.0, 0.0, 0.0);
    document->setState(state);
    const double before = document->report().tomMax;
    QCOMPARE(document->suggestion().status, TipOverStatus::Stop);
    QVERIFY(document->recovery().needed);
    QVERIFY(panel->recoveryLabel()->isVisibleTo(panel));
    QVERIFY(panel->recoveryLabel()->text().contains("Recovery"));
    QVERIFY(panel->stepButton()->isEnabled());
    const double stepShown = stepTomMaxShown(*panel);
    panel->stepButton()->click();
    const Report after = coreReport(document->parameters(), document->state());
    QVERIFY(std::abs(after.tomMax - stepShown) <= 0.005 + 1e-12);
    QVERIFY2(after.tomMax < before, qPrintable(QString("%1 → %2").arg(before).arg(after.tomMax)));
    // Never reversing: braking is eased or kept, v_x stays forward.
    QVERIFY(document->state().platform.velocity.x() >= 0.0);
    QCOMPARE(document->state().slope, state.slope);
    QCOMPARE(document->state().payload.mass, state.payload.mass);
  }

  void autoAvoidRunsTheSimulatorAndStops() {
    MainWindow window;
    QVERIFY2(window.openSession(kNearTipping, true), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    AvoidancePanel* panel = window.avoidancePanel();
    const State edited = document->state();
    panel->autoAvoidDuration()->setValue(0.5);
    panel->autoAvoidButton()->click();
    QVERIFY(document->isSimulating());
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    QVERIFY(window.timeline()->isPlaying());
    QCOMPARE(panel->autoAvoidButton()->text(), QString("Stop auto-avoid"));
    // Stopped at the first safe instant, or at the time set.
    const Playback& run = *document->playback();
    const SimulationHistory& h = run.simulation.history;
    const bool safeAtEnd = h.status.back() == TipOverStatus::Safe;
    QVERIFY(safeAtEnd || std::abs(h.time.back() - 0.5) < 1e-9);
    // Heading, slope and payload are the user's; v_x never passes through zero.
    for (int k = 0; k < h.samples(); ++k) {
      QCOMPARE(h.heading[static_cast<std::size_t>(k)], edited.heading);
      QVERIFY2(h.platformVelocity(0, k) >= -1e-12,  // the integration's rounding at standstill
               qPrintable(QString("v_x %1 at %2 s").arg(h.platformVelocity(0, k)).arg(h.time[k])));
      QCOMPARE(h.platformVelocity(1, k), 0.0);
      QCOMPARE(h.platformVelocity(2, k), 0.0);
    }
    const State shown = document->state();
    QCOMPARE(shown.slope, edited.slope);
    QCOMPARE(shown.payload.mass, edited.payload.mass);
    // The core's numbers at the instant shown are the document's.
    QCOMPARE(coreReport(document->parameters(), shown).tomMax, document->report().tomMax);
    // Pressing stop ends the playback.
    panel->autoAvoidButton()->click();
    QVERIFY(!window.timeline()->isPlaying());
    QCOMPARE(panel->autoAvoidButton()->text(), QString("Auto-avoid"));
  }

  void theTeachingPresetOverlaysTheRunWithoutAvoidance() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    QVERIFY2(window.playTeachingPreset(true), qPrintable(window.lastError()));
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    const Playback& run = *document->playback();
    QVERIFY(run.baseline != nullptr);
    QCOMPARE(run.baseline->history.samples(), run.samples());
    document->showScenarioSample(run.samples() - 1);
    SigmaHistory* chart = window.sigmaHistory();
    chart->refreshNow();
    // Two series of each: the run under scheme 3 and, dashed, the one without avoidance.
    QVERIFY(chart->baselineTomMax()->isVisible());
    QVERIFY(chart->baselineTomMax()->name().contains("without avoidance"));
    QCOMPARE(chart->baselineTomMax()->count(), run.samples());
    QCOMPARE(chart->baselineSqrtSigma()->count(), run.samples());
    double withoutHighest = -INFINITY, withHighest = -INFINITY;
    for (const QPointF& p : chart->baselineTomMax()->points())
      withoutHighest = std::max(withoutHighest, p.y());
    for (int k = 0; k < run.samples(); ++k)
      withHighest =
          std::max(withHighest, run.simulation.history.tomMax[static_cast<std::size_t>(k)]);
    QVERIFY2(withoutHighest > 0.0, qPrintable(QString::number(withoutHighest)));  // tips
    QVERIFY2(withHighest < 0.0, qPrintable(QString::number(withHighest)));        // upright
    QCOMPARE(withoutHighest, run.baseline->summary.tomMax);
    // Both in the chart's CSV.
    const QString csv = chart->csv();
    QVERIFY(csv.contains("tom_max_without_avoidance_Nm"));
    QVERIFY(csv.contains("sqrt_sigma_without_avoidance_Nm"));
  }
};

QTEST_MAIN(GuiAvoid)
#include "test_gui_avoid.moc"
