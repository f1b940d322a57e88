// Tipover Studio's scenarios on the offscreen platform: what the views show at an instant of
// a played scenario is what the core's simulate() recorded there, and what the core's
// evaluate() says for that instant's state, computed here with a simulation of our own.
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "finish_run.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/timeline.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// The paper robot's case `caseNumber` under `scheme`, simulated here.
struct CoreRun {
  LoadedRobot robot;
  Scenario scenario;
  Simulation simulation;
};

CoreRun simulateHere(int caseNumber, AvoidanceScheme scheme,
                     double lambda = kPaperCase1DefaultLambda) {
  CoreRun run{loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}}), {}, {}};
  run.scenario = paperCase(run.robot.model, run.robot.parameters, caseNumber, scheme, lambda);
  run.simulation = simulate(run.robot.model, run.scenario);
  return run;
}

// The state the simulator evaluated at sample k.
State stateOfSample(const CoreRun& run, int k) {
  return recordedState(run.scenario, run.simulation.history, k);
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  file.open(QIODevice::WriteOnly);
  file.write(text);
  return path;
}

// The σ history shows the recorded samples 0 … k.
void expectHistoryUpTo(const HistoryModel& samples, const SimulationHistory& h, int k) {
  QCOMPARE(samples.rowCount(), k + 1);
  QCOMPARE(samples.columnCount(), 3 + 4);
  QCOMPARE(samples.value(k, HistoryModel::Time), h.time[k]);
  QCOMPARE(samples.value(k, HistoryModel::SqrtSigma), h.sqrtSigma[k]);
  QCOMPARE(samples.value(k, HistoryModel::TomMax), h.tomMax[k]);
  for (int i = 0; i < 4; ++i) QCOMPARE(samples.value(k, HistoryModel::FirstTom + i), h.tom(i, k));
}

}  // namespace

class StudioScenarioTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void scrubbingShowsTheRecordedInstantEverywhere() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    window.resize(1400, 900);
    StudioDocument* document = window.document();
    const State live = document->state();

    QVERIFY2(window.runScenario({3, AvoidanceScheme::ArmAdjustment, 0.0, {}}, true),
             qPrintable(window.lastError()));
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    const CoreRun run = simulateHere(3, AvoidanceScheme::ArmAdjustment);
    const SimulationHistory& h = run.simulation.history;
    QVERIFY(document->playback() != nullptr);
    QCOMPARE(document->playback()->samples(), h.samples());

    // Scrub to t = 1 s with the slider.
    const int k = 1000;
    QVERIFY(std::abs(h.time[k] - 1.0) < 1e-12);
    window.timeline()->slider()->setValue(k);
    QCOMPARE(document->playback()->sample, k);
    QCOMPARE(window.timeline()->timeLabel()->text(), QString("t = 1.000 s / 2.000 s"));

    // The core's evaluate() of that instant's state, with the parameters the scenario runs under.
    const State expected = stateOfSample(run, k);
    Workspace ws = makeWorkspace(run.robot.model);
    const Report& report = evaluate(run.robot.model, run.scenario.parameters, expected, ws);
    for (int i = 0; i < 4; ++i) QVERIFY(std::abs(report.tom[i] - h.tom(i, k)) < 1e-9);

    window.tomBars()->refreshNow();
    const QStringList labels = window.polygonView()->axisLabels();
    QCOMPARE(labels.size(), 4);
    for (int i = 0; i < 4; ++i) {
      QVERIFY2(std::abs(window.tomBars()->barValue(i) - h.tom(i, k)) < 1e-9,
               qPrintable(QString::number(i)));
      QCOMPARE(window.tomBars()->barState(i),
               marginBand(report.tom[i], run.scenario.parameters.margins));
      QCOMPARE(labels[i], QString("%1 N·m").arg(report.tom[i], 0, 'f', 1));
    }
    for (int j = 0; j < 6; ++j) {
      QCOMPARE(window.jointPanel()->slider(j)->value(),
               static_cast<int>(std::lround(h.q(j, k) * kDegreesPerRadian * 10)));
      QVERIFY(std::abs(window.jointPanel()->positionBox(j)->value() -
                       h.q(j, k) * kDegreesPerRadian) < 0.005 + 1e-9);
    }
    QVERIFY((document->state().platform.velocity - h.platformVelocity.col(k)).norm() < 1e-15);
    QCOMPARE(document->report().tomMax, report.tomMax);

    expectHistoryUpTo(*window.sigmaHistory()->model(), h, k);

    // One sample forward and back.
    window.timeline()->stepBy(1);
    QCOMPARE(document->playback()->sample, k + 1);
    QCOMPARE(window.jointPanel()->positionBox(1)->value(),
             std::round(h.q(1, k + 1) * kDegreesPerRadian * 100) / 100);
    window.timeline()->stepBy(-2);
    QCOMPARE(document->playback()->sample, k - 1);

    // Playing moves the time forward on its own, here at twice real time.
    window.timeline()->setSpeed(2.0);
    QCOMPARE(window.timeline()->speed(), 2.0);
    window.timeline()->play();
    QVERIFY(window.timeline()->isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(document->playback()->sample > k + 50, 3000);
    window.timeline()->pause();

    // Back to live: the state edited before the scenario, the live σ history again.
    document->leaveScenario();
    QVERIFY(document->playback() == nullptr);
    QVERIFY(sameState(document->state(), live));
    QCOMPARE(window.timeline()->slider()->isEnabled(), false);

    // An edit while a scenario shows goes live from the instant shown.
    QVERIFY(window.runScenario({3, AvoidanceScheme::ArmAdjustment, 0.0, {}}, true));
    QVERIFY(finishRun(window));
    window.timeline()->slider()->setValue(k);
    window.jointPanel()->slider(0)->setValue(200);
    QVERIFY(document->playback() == nullptr);
    QVERIFY(std::abs(document->state().q[0] - 20.0 / kDegreesPerRadian) < 1e-12);
    QCOMPARE(document->state().q[1], h.q(1, k));
  }

  void autoAvoidSimulatesTheEditedStateAndPlaysIt() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    document->setPlatformVelocity(Vec3(0.1, 0.0, 0.0));
    document->setSlope(2.0 / kDegreesPerRadian);
    const State edited = document->state();
    window.avoidancePanel()->autoAvoidDuration()->setValue(1.0);
    window.avoidancePanel()->autoAvoidButton()->click();
    QVERIFY(document->isSimulating());
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    QVERIFY(document->playback()->source.isAutoAvoid());
    QVERIFY(window.timeline()->isPlaying());
    window.timeline()->pause();

    // The same run by hand: the arm holds the edited q, ξ stays, scheme 3 at the 1 ms period,
    // no ramp on the avoidance's rates, the platform step on v_x only (never turning).
    const LoadedRobot robot = loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}});
    Scenario scenario;
    scenario.initial = edited;
    scenario.platform.segments = {{0.0, Vec3(0.1, 0.0, 0.0), Vec3::Zero()}};
    scenario.duration = 1.0;
    scenario.parameters = robot.parameters;
    scenario.parameters.scheme = AvoidanceScheme::ArmAndPlatform;
    scenario.parameters.platformStepAxes = PlatformStepAxes::Forward;
    const Simulation expected = simulate(robot.model, scenario);
    const SimulationHistory& h = document->playback()->simulation.history;
    QCOMPARE(h.samples(), 1001);
    QCOMPARE(h.q, expected.history.q);
    QCOMPARE(h.tom, expected.history.tom);
    QVERIFY(h.sigma.back() < h.sigma.front());
    // A session keeps the edited state, not the run.
    QTemporaryDir dir;
    QVERIFY(window.saveSession(dir.filePath("auto.json")));
    QFile saved(dir.filePath("auto.json"));
    QVERIFY(saved.open(QIODevice::ReadOnly));
    QVERIFY(!saved.readAll().contains("\"scenario\""));
    // Back to live: the state edited before the run.
    document->leaveScenario();
    QVERIFY(sameState(document->state(), edited));
  }

  void scenarioCsvReadsBackAsTheHistory() {
    QTemporaryDir dir;
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    QVERIFY(window.runScenario({1, AvoidanceScheme::None, 0.1, {}}, true));
    QVERIFY(finishRun(window));
    const QString path = dir.filePath("case1.csv");
    QVERIFY(window.exportScenarioCsv(path));

    const CoreRun run = simulateHere(1, AvoidanceScheme::None, 0.1);
    const SimulationHistory& h = run.simulation.history;
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(static_cast<int>(lines.size()), h.samples() + 1);
    QCOMPARE(
        lines[0],
        QString(
            "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,v_x,v_y,w_z,tom_1,tom_2,tom_3,tom_4,"
            "dtom_1,dtom_2,dtom_3,dtom_4,sigma,sqrt_sigma,support_1,support_2,support_3,support_4,"
            "tau_1,tau_2,tau_3,tau_4,tau_5,tau_6,status"));
    const QStringList last = lines.last().split(',');
    QCOMPARE(last.size(), 37);
    const int k = h.samples() - 1;
    QCOMPARE(last[0].toDouble(), h.time[k]);
    for (int j = 0; j < 6; ++j) QCOMPARE(last[1 + j].toDouble(), h.q(j, k));
    QCOMPARE(last[13].toDouble(), h.platformVelocity(0, k));
    // Case 1 with λ = 0.1: v_x = 0.04 λ t.
    QVERIFY(std::abs(last[13].toDouble() - 0.04 * 0.1 * h.time[k]) < 1e-12);
    for (int i = 0; i < 4; ++i) QCOMPARE(last[16 + i].toDouble(), h.tom(i, k));
    QCOMPARE(last[24].toDouble(), h.sigma[k]);
    for (int j = 0; j < 6; ++j) QCOMPARE(last[30 + j].toDouble(), h.jointTorque(j, k));
    // Algorithm 1's verdict for TOM_max against the margins.
    const TipOverMargins& margins = run.scenario.parameters.margins;
    const double tomMax = *std::max_element(h.tom.col(k).begin(), h.tom.col(k).end());
    QCOMPARE(last[36], QString(tomMax > margins.tom1    ? "stop"
                               : tomMax >= margins.tom2 ? "avoiding"
                                                        : "safe"));

    // Nothing to export in live editing: an error, no file.
    window.document()->leaveScenario();
    QVERIFY(!window.exportScenarioCsv(dir.filePath("none.csv")));
    QVERIFY(!QFile::exists(dir.filePath("none.csv")));
  }

  void scenarioFileRunsAndMalformedOnesGiveAnError() {
    QTemporaryDir dir;
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));

    // docs/scenario-format.md's case 3 under scheme 2, as a file: the paper case's numbers.
    const QString good = writeFile(dir, "case3.json", R"({
      "robot": {"model": "paper-wmm"}, "name": "case 3, scheme 2", "duration": 2.0, "time_step": 0.001,
      "initial": {"q": {"joint_1": 0.2617993877991494, "joint_2": 1.5707963267948966,
                        "joint_3": -2.0943951023931953, "joint_5": 0.5235987755982988},
                  "payload": {"mass": 1.0, "com": [0.0, 0.0, 0.05]}},
      "platform": [{"start": 0, "velocity": [0.1, 0, 0]}], "arm": {"type": "hold"}, "scheme": 2,
      "gains": {"joints": 1e-4, "platform": [0.2, 0.2, 0.6]},
      "margins": {"tom1": -10, "tom2": -600}, "rolling_friction": 0.02})");
    QVERIFY2(window.openScenario(good, true), qPrintable(window.lastError()));
    QVERIFY2(finishRun(window), qPrintable(window.lastError()));
    window.document()->showScenarioTime(1.0);
    const CoreRun run = simulateHere(3, AvoidanceScheme::ArmAdjustment);
    for (int i = 0; i < 4; ++i)
      QVERIFY(std::abs(window.document()->report().tom[i] - run.simulation.history.tom(i, 1000)) <
              1e-9);

    const QString wrongType = writeFile(dir, "wrong-type.json", R"({"duration": "long"})");
    QVERIFY(!window.openScenario(wrongType, true));
    QVERIFY2(
        window.lastError().contains("wrong-type.json") && window.lastError().contains("duration"),
        qPrintable(window.lastError()));
    // What was shown stays.
    QVERIFY(window.document()->playback() != nullptr);
    QCOMPARE(window.document()->playback()->source.file, QFileInfo(good).absoluteFilePath());

    const QString notJson = writeFile(dir, "not-json.json", "{\"duration\": 2.0,");
    QVERIFY(!window.openScenario(notJson, true));
    QVERIFY2(window.lastError().contains("not-json.json"), qPrintable(window.lastError()));

    const QString badJoint =
        writeFile(dir, "bad-joint.json", R"({"initial": {"q": {"elbow": 1.0}}})");
    QVERIFY(!window.openScenario(badJoint));  // with the dialog: it opens without blocking
    QVERIFY2(window.lastError().contains("bad-joint.json") && window.lastError().contains("elbow"),
             qPrintable(window.lastError()));

    QVERIFY(!window.openScenario(dir.filePath("missing.json"), true));
    QVERIFY2(window.lastError().contains("missing.json"), qPrintable(window.lastError()));
    QCOMPARE(QString::fromStdString(window.document()->model().name()), QString("paper-wmm"));
  }

  void sessionRoundTripWithAScenario() {
    QTemporaryDir dir;
    const QString path = dir.filePath("scenario-session.json");
    State edited;
    {
      MainWindow window;
      QVERIFY(window.openModel("paper-wmm", {}, true));
      window.document()->setJointPosition(0, 0.3);
      edited = window.document()->state();
      QVERIFY(window.runScenario({1, AvoidanceScheme::ArmAndPlatform, 0.15, {}}, true));
      QVERIFY(finishRun(window));
      window.document()->showScenarioTime(1.25);
      QVERIFY(window.saveSession(path));
    }
    MainWindow reopened;
    QVERIFY2(reopened.openSession(path, true), qPrintable(reopened.lastError()));
    QVERIFY2(finishRun(reopened), qPrintable(reopened.lastError()));
    const Playback* playback = reopened.document()->playback();
    QVERIFY(playback != nullptr);
    QCOMPARE(playback->source.paperCase, 1);
    QCOMPARE(playback->source.scheme, AvoidanceScheme::ArmAndPlatform);
    QCOMPARE(playback->source.lambda, 0.15);
    QCOMPARE(playback->sample, 1250);
    QCOMPARE(reopened.timeline()->slider()->value(), 1250);
    const CoreRun run = simulateHere(1, AvoidanceScheme::ArmAndPlatform, 0.15);
    QVERIFY(sameState(reopened.document()->state(), stateOfSample(run, 1250)));
    // Back to live: the state edited before the scenario was kept in the session.
    reopened.document()->leaveScenario();
    QVERIFY((reopened.document()->state().q - edited.q).norm() < 1e-12);

    // The shipped example: case 3 under scheme 2 at t = 1 s.
    QVERIFY2(reopened.openSession(TIPOVER_SESSIONS_DIR "/paper-case3-scheme2.json", true),
             qPrintable(reopened.lastError()));
    QVERIFY2(finishRun(reopened), qPrintable(reopened.lastError()));
    QCOMPARE(reopened.document()->playback()->source.paperCase, 3);
    QCOMPARE(reopened.document()->playback()->sample, 1000);
    QVERIFY(!reopened.document()->isModified());

    // A session naming a scenario file that is not there opens with an error naming it.
    const QString broken =
        writeFile(dir, "broken-session.json", R"({"format": "tipover-studio-session",
      "model": {"urdf": "paper-wmm"}, "state": {}, "scenario": {"file": "gone.json", "time_s": 1.0}})");
    QVERIFY(!reopened.openSession(broken, true));
    QVERIFY2(reopened.lastError().contains("gone.json"), qPrintable(reopened.lastError()));
    const QString badCase =
        writeFile(dir, "bad-case-session.json", R"({"format": "tipover-studio-session",
      "model": {"urdf": "paper-wmm"}, "state": {}, "scenario": {"paper_case": 7, "scheme": 2}})");
    QVERIFY(!reopened.openSession(badCase, true));
    QVERIFY2(reopened.lastError().contains("scenario.paper_case"),
             qPrintable(reopened.lastError()));
  }
};

QTEST_MAIN(StudioScenarioTest)
#include "test_gui_scenario.moc"
