// Undo and redo in Tipover Studio: each edit (a slider drag, a payload change, a reset) is one
// command, and after each undo or redo the document shows the state it should, with the core's
// evaluate() of that state computed here. Reset arm and Reset environment touch only their
// part; the margins TOM_1 and TOM_2 are edited, saved in the session and read back; an edit
// while a run is shown forks a live state and its undo shows the run again.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>

#include "finish_run.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/timeline.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

// The document shows `expected`, and its report is the core's evaluate() of it, done here.
void expectShows(const StudioDocument& document, const State& expected) {
  QVERIFY(sameState(document.state(), expected));
  Workspace ws = makeWorkspace(document.model());
  const Report& report = evaluate(document.model(), document.parameters(), expected, ws);
  QCOMPARE(document.report().tom.size(), report.tom.size());
  for (std::size_t i = 0; i < report.tom.size(); ++i)
    QCOMPARE(document.report().tom[i], report.tom[i]);
  QCOMPARE(document.report().tomMax, report.tomMax);
}

}  // namespace

class StudioUndoTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aSliderDragIsOneCommand() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    QUndoStack* stack = document->undoStack();
    const State start = document->state();
    QCOMPARE(stack->count(), 0);

    QSlider* elbow = window.jointPanel()->slider(2);
    elbow->setSliderDown(true);  // pressed
    for (int value : {-1150, -1000, -900, -800}) elbow->setValue(value);
    elbow->setSliderDown(false);  // released
    QCOMPARE(stack->count(), 1);
    State moved = start;
    moved.q[2] = -80.0 * kRadiansPerDegree;
    QVERIFY(std::abs(document->state().q[2] - moved.q[2]) < 1e-12);
    moved.q[2] = document->state().q[2];
    expectShows(*document, moved);

    stack->undo();
    expectShows(*document, start);
    QCOMPARE(elbow->value(), static_cast<int>(std::lround(start.q[2] / kRadiansPerDegree * 10)));
    stack->redo();
    expectShows(*document, moved);

    // A second drag is a second command.
    elbow->setSliderDown(true);
    elbow->setValue(-700);
    elbow->setSliderDown(false);
    QCOMPARE(stack->count(), 2);
  }

  void aPayloadChangeUndoesAndRedoes() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    const State start = document->state();
    QCOMPARE(start.payload.mass, 1.0);  // the paper's 1 kg
    window.motionPanel()->payloadMassBox()->setValue(20.0);
    State heavy = start;
    heavy.payload.mass = 20.0;
    expectShows(*document, heavy);

    document->undoStack()->undo();
    expectShows(*document, start);
    QCOMPARE(window.motionPanel()->payloadMassBox()->value(), 1.0);
    document->undoStack()->redo();
    expectShows(*document, heavy);
    QCOMPARE(window.motionPanel()->payloadMassBox()->value(), 20.0);
  }

  void resetEnvironmentIsOneCommandAndLeavesTheArm() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    const State start = document->state();
    document->setPayload({20.0, Vec3(0.0, 0.0, 0.05)});
    document->setSlope(5.0 * kRadiansPerDegree);
    document->setPlatformVelocity(Vec3(0.3, 0.0, 0.1));
    document->setJointPosition(1, 1.2);
    const State edited = document->state();
    const int before = document->undoStack()->count();

    document->resetEnvironment();
    QCOMPARE(document->undoStack()->count(), before + 1);
    State expected = start;
    expected.q = edited.q;  // the arm stays
    expectShows(*document, expected);
    QCOMPARE(document->state().payload.mass, 1.0);

    document->undoStack()->undo();
    expectShows(*document, edited);
    document->undoStack()->redo();
    expectShows(*document, expected);
  }

  void resetArmLeavesThePayloadAndTheGround() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    const State start = document->state();
    document->setPayload({20.0, Vec3::Zero()});
    document->setSlope(3.0 * kRadiansPerDegree);
    document->setJointPosition(0, 0.8);
    document->setJointRate(3, 0.5);
    State expected = document->state();
    document->resetArm();
    expected.q = start.q;
    expected.qd = start.qd;
    expected.qdd = start.qdd;
    expectShows(*document, expected);
    QCOMPARE(document->state().payload.mass, 20.0);
    document->undoStack()->undo();
    QCOMPARE(document->state().q[0], 0.8);
  }

  void theMarginsAreEditedUndoneAndSavedInTheSession() {
    QTemporaryDir dir;
    const QString path = dir.filePath("margins.json");
    {
      MainWindow window;
      QVERIFY(window.openModel("paper-wmm", {}, true));
      StudioDocument* document = window.document();
      QCOMPARE(document->editedParameters().margins.tom2, -600.0);  // Table 1's
      window.motionPanel()->tom2Box()->setValue(-400.0);
      window.motionPanel()->tom1Box()->setValue(-50.0);
      QCOMPARE(document->parameters().margins.tom2, -400.0);
      QCOMPARE(document->parameters().margins.tom1, -50.0);
      // The bars' colours follow: each axis is Algorithm 1's band of its TOM.
      window.tomBars()->refreshNow();
      for (int i = 0; i < 4; ++i)
        QCOMPARE(window.tomBars()->barState(i),
                 marginBand(document->report().tom[i], document->parameters().margins));
      QVERIFY(window.tomBars()->marginLegend()->text().contains("-400"));
      QVERIFY(window.tomBars()->marginLegend()->text().contains("avoidance acts"));
      document->undoStack()->undo();
      QCOMPARE(document->parameters().margins.tom1, -10.0);
      QCOMPARE(window.motionPanel()->tom1Box()->value(), -10.0);
      document->undoStack()->redo();
      // TOM_2 above TOM_1 is refused and changes nothing.
      window.motionPanel()->tom2Box()->setValue(-20.0);
      QCOMPARE(document->parameters().margins.tom2, -400.0);
      window.motionPanel()->tom2Box()->setValue(-400.0);
      QVERIFY(window.saveSession(path));
    }
    MainWindow reopened;
    QVERIFY2(reopened.openSession(path, true), qPrintable(reopened.lastError()));
    QCOMPARE(reopened.document()->editedParameters().margins.tom1, -50.0);
    QCOMPARE(reopened.document()->editedParameters().margins.tom2, -400.0);
    QCOMPARE(reopened.motionPanel()->tom2Box()->value(), -400.0);
    QCOMPARE(reopened.document()->undoStack()->count(), 0);
    // A session written before the margins were kept loads with the profile's.
    MainWindow older;
    QVERIFY2(older.openSession(TIPOVER_SESSIONS_DIR "/paper-case3-scheme2.json", true),
             qPrintable(older.lastError()));
    QCOMPARE(older.document()->editedParameters().margins.tom2, -600.0);
  }

  void anEditDuringARunForksAndItsUndoShowsTheRunAgain() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    QVERIFY(window.runScenario({3, AvoidanceScheme::None, 0.0, {}}, true));
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    const int k = 1500;
    document->showScenarioSample(k);
    const State shown = document->state();
    const SimulationHistory& h = document->playback()->simulation.history;
    // The avoidance panel says what the scheme-1 run did at the instant.
    QVERIFY2(window.avoidancePanel()->statusLabel()->text().startsWith(
                 QString::fromUtf8(toString(h.status[k]))),
             qPrintable(window.avoidancePanel()->statusLabel()->text()));
    QCOMPARE(window.avoidancePanel()->actionLabel()->text(),
             QString::fromUtf8(toString(h.action[k])));
    QCOMPARE(window.avoidancePanel()->schemeBox()->currentData().toInt(), 1);

    document->setJointPosition(4, 0.9);
    QVERIFY(document->playback() == nullptr);  // live, from the instant shown
    State forked = shown;
    forked.q[4] = 0.9;
    expectShows(*document, forked);

    document->undoStack()->undo();
    QVERIFY(document->playback() != nullptr);
    QCOMPARE(document->playback()->sample, k);
    expectShows(*document, shown);
    document->undoStack()->redo();
    QVERIFY(document->playback() == nullptr);
    expectShows(*document, forked);
    // Back to the run; a slider drag there forks once, and one undo shows the run again.
    document->undoStack()->undo();
    const int commands = document->undoStack()->count();
    QSlider* wrist = window.jointPanel()->slider(4);
    wrist->setSliderDown(true);
    for (int value : {400, 450, 500}) wrist->setValue(value);
    wrist->setSliderDown(false);
    QVERIFY(document->playback() == nullptr);
    QCOMPARE(document->undoStack()->count(), commands);  // replaced the undone fork
    QVERIFY(std::abs(document->state().q[4] - 50.0 * kRadiansPerDegree) < 1e-12);
    document->undoStack()->undo();
    QVERIFY(document->playback() != nullptr);
    expectShows(*document, shown);
  }

  void theSchemeHasOneSource() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    QComboBox* scheme = window.avoidancePanel()->schemeBox();
    scheme->setCurrentIndex(scheme->findData(2));
    QCOMPARE(document->editedParameters().scheme, AvoidanceScheme::ArmAdjustment);
    QCOMPARE(window.timeline()->selectedPaperCase().scheme, AvoidanceScheme::ArmAdjustment);
    document->undoStack()->undo();
    QCOMPARE(document->editedParameters().scheme, AvoidanceScheme::ArmAndPlatform);
    QCOMPARE(scheme->currentData().toInt(), 3);
    QCOMPARE(window.timeline()->selectedPaperCase().scheme, AvoidanceScheme::ArmAndPlatform);
  }

  void aCameraPresetUndoes() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    const Camera before = window.robotView()->camera();
    QAction* top = nullptr;
    for (QAction* action : window.findChildren<QAction*>())
      if (action->text() == "&Top") top = action;
    QVERIFY(top != nullptr);
    top->trigger();
    QVERIFY(window.robotView()->camera().pitch != before.pitch);
    window.document()->undoStack()->undo();
    QCOMPARE(window.robotView()->camera().pitch, before.pitch);
    QCOMPARE(window.robotView()->camera().yaw, before.yaw);
  }
};

QTEST_MAIN(StudioUndoTest)
#include "test_gui_undo.moc"
