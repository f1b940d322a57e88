// Tipover Studio's window on the offscreen platform: what the panels show is what the core
// returns for the same state, computed here independently with a workspace of our own.
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QSlider>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The paper robot's q0 with joint `joint` moved to `degrees`, evaluated by the core.
struct CoreTruth {
  LoadedRobot robot;
  State state;
  Workspace ws;
  AvoidanceWorkspace avoidance;
};

CoreTruth truthFor(const State& state) {
  CoreTruth t{loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}}), state, {}, {}};
  t.ws = makeWorkspace(t.robot.model);
  t.avoidance = makeAvoidanceWorkspace(t.robot.model);
  evaluate(t.robot.model, t.robot.parameters, t.state, t.ws);
  return t;
}
}  // namespace

class StudioWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // A tool pull that lifts the ground's whole load (the normal force is affine in the tool
  // force, so the force is read off the unit pulls): the core has no ZMP, and the criteria
  // table says "undefined" rather than "nan".
  void criteriaRowsSayUndefinedWhenTheGroundCarriesNoLoad() {
    State state = makeState(loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}}).model);
    state.q << 0.26, 1.57, -2.09, 0.0, 0.52, 0.0;
    const auto pulled = [&state](const Vec3& force) {
      State s = state;
      s.toolWrench.head<3>() = force;
      return truthFor(s);
    };
    const double n0 = pulled(Vec3::Zero()).ws.report.normalForce;
    Vec3 gradient;
    for (int k = 0; k < 3; ++k) gradient[k] = pulled(Vec3::Unit(k)).ws.report.normalForce - n0;
    const CoreTruth truth = pulled(-n0 * gradient / gradient.squaredNorm());
    const Report& report = truth.ws.report;
    QVERIFY2(std::abs(report.normalForce) < 1e-9 * n0, qPrintable(QString::number(n0)));
    QVERIFY(std::isnan(report.zmpMargin));
    const std::vector<CriterionRow> rows = criteriaRows(truth.robot.model, report);
    QCOMPARE(rows[2].name, QString("ZMP margin"));
    QCOMPARE(rows[2].value, QString("undefined"));
    QCOMPARE(rows[2].verdict, QString("undefined: no normal load on the ground"));
    for (const CriterionRow& row : rows)
      QVERIFY2(!row.value.contains("nan", Qt::CaseInsensitive), qPrintable(row.value));
  }

  void movingAJointSliderUpdatesBarsPolygonAndSuggestions() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    window.resize(1400, 900);
    StudioDocument* document = window.document();

    // Joint 2 from 90° to 60° through its slider (0.1° steps).
    QSlider* slider = window.jointPanel()->slider(1);
    QCOMPARE(slider->value(), 900);
    slider->setValue(600);
    QCOMPARE(window.jointPanel()->positionBox(1)->value(), 60.0);

    State expected = readStateFile(document->model(), std::string(TIPOVER_SOURCE_MODELS_DIR) +
                                                          "/paper-wmm/states/q0-rest.json");
    expected.q[1] = 60.0 * kPi / 180.0;
    CoreTruth truth = truthFor(expected);
    QVERIFY(std::abs(document->state().q[1] - expected.q[1]) < 1e-12);
    const Report& report = truth.ws.report;
    const TipOverMargins& margins = truth.robot.parameters.margins;

    // TOM bars: one per axis, the core's value, in the set of its state.
    window.tomBars()->refreshNow();
    QCOMPARE(static_cast<int>(report.tom.size()), 4);
    for (int i = 0; i < 4; ++i) {
      QVERIFY2(std::abs(window.tomBars()->barValue(i) - report.tom[i]) < 1e-9,
               qPrintable(QString::number(i)));
      QCOMPARE(window.tomBars()->barState(i), marginBand(report.tom[i], margins));
    }

    // Polygon view: each axis labelled with the core's TOM; the ZMP drawn where the core puts it.
    const QStringList labels = window.polygonView()->axisLabels();
    QCOMPARE(labels.size(), 4);
    for (int i = 0; i < 4; ++i)
      QCOMPARE(labels[i], QString("%1 N·m").arg(report.tom[i], 0, 'f', 1));
    const QImage polygon = window.polygonView()->grab().toImage();
    const QPointF zmp = window.polygonView()->toWidget(report.zmp) * polygon.devicePixelRatio();
    const QColor atZmp = polygon.pixelColor(zmp.toPoint());
    QVERIFY2(atZmp.red() > 180 && atZmp.green() < 80 && atZmp.blue() > 150,
             qPrintable(atZmp.name()));

    // Suggestions: Algorithm 1's answer for the same state.
    const Suggestion& suggestion =
        suggestAvoidance(truth.robot.model, document->parameters(), expected, truth.avoidance);
    QCOMPARE(window.avoidancePanel()->actionLabel()->text(),
             QString::fromUtf8(toString(suggestion.action)));
    const QAbstractItemModel* table = window.avoidancePanel()->table()->model();
    const auto cell = [](const QAbstractItemModel* model, int row, int column,
                         int role = Qt::DisplayRole) {
      return model->index(row, column).data(role);
    };
    QCOMPARE(cell(table, 0, 1).toString(), QString::number(suggestion.sigma, 'f', 0));
    QCOMPARE(cell(table, 0, 2).toString(), QString::number(suggestion.expectedSigma, 'f', 0));
    QCOMPARE(cell(table, 2, 1).toString(), QString::number(report.tomMax, 'f', 2));
    QCOMPARE(table->rowCount(), 3 + 6 + 3);
    // Joint 1's suggested change, in °/s with its sign.
    const double change = suggestion.jointRates[0] * 180.0 / kPi;
    QCOMPARE(cell(table, 3, 2).toString(),
             QString("%1%2").arg(change >= 0 ? "+" : "").arg(change, 0, 'f', 3));

    // Criteria: TOM_max and the ZMP margin as the core gives them.
    const QAbstractItemModel* criteria = window.criteriaPanel()->table()->model();
    QVERIFY(cell(criteria, 0, 1).toString().startsWith(QString::number(report.tomMax, 'f', 1)));
    QCOMPARE(cell(criteria, 2, 1).toString(), QString("%1 m").arg(report.zmpMargin, 0, 'f', 3));

    // The axes table: one row per axis with the core's TOM, TOM_opt, ΔTOM and support force.
    const QAbstractItemModel* axes = window.tomBars()->table()->model();
    QCOMPARE(axes->rowCount(), 4);
    const QStringList names{"TOA12", "TOA24", "TOA43", "TOA31"};
    for (int i = 0; i < 4; ++i) {
      QCOMPARE(cell(axes, i, 0).toString(), names[i]);
      QCOMPARE(cell(axes, i, 1, kValueRole).toDouble(), report.tom[i]);
      QCOMPARE(cell(axes, i, 1).toString(), QString::number(report.tom[i], 'f', 1));
      QCOMPARE(cell(axes, i, 2, kValueRole).toDouble(), report.tomOpt[i]);
      QCOMPARE(cell(axes, i, 3, kValueRole).toDouble(), report.deltaTom[i]);
      QCOMPARE(cell(axes, i, 4, kValueRole).toDouble(), report.supportForces[i]);
      const AxisState state = marginBand(report.tom[i], margins);
      QCOMPARE(cell(axes, i, 5).toString(),
               QStringList({"safe", "avoid", "stop"})[static_cast<int>(state)]);
      QVERIFY(cell(axes, i, 5, Qt::ToolTipRole).toString().endsWith(toString(state)));
    }
  }

  void applyingOneStepFollowsTheSuggestionForOnePeriod() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    document->setJointRate(1, 0.1);
    const State before = document->state();
    CoreTruth truth = truthFor(before);
    const Suggestion& suggestion =
        suggestAvoidance(truth.robot.model, document->parameters(), before, truth.avoidance);
    QVERIFY(suggestion.action == AvoidanceAction::AdjustArm ||
            suggestion.action == AvoidanceAction::AdjustArmAndPlatform);
    const double period = document->parameters().period;
    document->applySuggestion();
    // q moves by the commanded rates over one period, which become the state's rates: the
    // state is the one the suggestion predicted, and so are its numbers.
    const State& after = document->state();
    for (int i = 0; i < 6; ++i) {
      const double commanded = before.qd[i] + suggestion.jointRates[i];
      QVERIFY(std::abs(after.q[i] - (before.q[i] + commanded * period)) < 1e-15);
      QVERIFY(std::abs(after.qd[i] - commanded) < 1e-15);
    }
    QVERIFY(after.platform.velocity ==
            before.platform.velocity + suggestion.platformVelocityChange);
    QCOMPARE(document->report().sigma, truthFor(after).ws.report.sigma);
    QCOMPARE(document->report().sigma, suggestion.expectedSigma);
    QCOMPARE(document->report().tomMax, suggestion.expectedTomMax);
  }

  void sessionSaveAndOpenRoundTrip() {
    QTemporaryDir dir;
    const QString path = dir.filePath("session.json");
    State saved;
    Camera camera;
    {
      MainWindow window;
      QVERIFY(window.openModel("paper-wmm", {}, true));
      StudioDocument* document = window.document();
      document->setJointPosition(0, 0.4);
      document->setJointRate(2, -0.3);
      document->setSlope(3.0 * kPi / 180.0);
      document->setHeading(30.0 * kPi / 180.0);
      document->setPlatformVelocity(Vec3(0.2, 0.0, 0.1));
      document->setPayload({2.5, Vec3(0.0, 0.01, 0.07)});
      QVERIFY(document->isModified());
      camera = Camera::framing(Eigen::Vector3f(0.1f, 0.2f, 0.3f), 0.8f, Camera::Preset::Side);
      window.robotView()->setCamera(camera);
      QVERIFY(window.saveSession(path));
      QVERIFY(!document->isModified());
      saved = document->state();
    }
    MainWindow reopened;
    QVERIFY2(reopened.openSession(path, true), qPrintable(reopened.lastError()));
    const State& s = reopened.document()->state();
    for (int i = 0; i < s.q.size(); ++i) {
      QVERIFY(std::abs(s.q[i] - saved.q[i]) < 1e-12);
      QVERIFY(std::abs(s.qd[i] - saved.qd[i]) < 1e-12);
    }
    QVERIFY(std::abs(s.slope - saved.slope) < 1e-12);
    QVERIFY(std::abs(s.heading - saved.heading) < 1e-12);
    QVERIFY((s.platform.velocity - saved.platform.velocity).norm() < 1e-12);
    QCOMPARE(s.payload.mass, saved.payload.mass);
    QVERIFY((s.payload.com - saved.payload.com).norm() < 1e-12);
    QVERIFY((reopened.robotView()->camera().target - camera.target).norm() < 1e-6f);
    QCOMPARE(reopened.robotView()->camera().yaw, camera.yaw);
    QVERIFY(!reopened.document()->isModified());
  }

  void shippedNearTippingSessionOpens() {
    MainWindow window;
    QVERIFY2(window.openSession(TIPOVER_SESSIONS_DIR "/paper-wmm-near-tipping.json", true),
             qPrintable(window.lastError()));
    const State& s = window.document()->state();
    QCOMPARE(s.q[2], -0.2);
    QCOMPARE(s.platform.acceleration.x(), -3.0);
    QCOMPARE(s.payload.mass, 20.0);
    const CoreTruth truth = truthFor(s);
    QCOMPARE(window.document()->report().tomMax, truth.ws.report.tomMax);
    QVERIFY(truth.ws.report.tomMax > truth.robot.parameters.margins.tom2);
  }

  void historyCsvReadsBackAsRecorded() {
    QTemporaryDir dir;
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    for (int k = 1; k <= 5; ++k) document->setJointPosition(1, (90.0 - 6.0 * k) * kPi / 180.0);
    const HistoryModel* samples = window.sigmaHistory()->model();
    QCOMPARE(samples->rowCount(), 6);  // the opening evaluation and five moves

    const QString path = dir.filePath("history.csv");
    QVERIFY(window.exportHistoryCsv(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 7);
    // Live samples are numbered by edit, not timed.
    QCOMPARE(lines[0], QString("edit,sqrt_sigma_Nm,tom_max_Nm,tom_axis_1_Nm,tom_axis_2_Nm,tom_"
                               "axis_3_Nm,tom_axis_4_Nm"));
    for (int k = 1; k < lines.size(); ++k) QCOMPARE(lines[k].split(',')[0].toDouble(), k);
    // The last row is the core's answer for the last state.
    const CoreTruth truth = truthFor(document->state());
    const QStringList last = lines.last().split(',');
    QCOMPARE(last.size(), 7);
    QVERIFY(std::abs(last[1].toDouble() - std::sqrt(truth.ws.report.sigma)) <
            1e-9 * std::sqrt(truth.ws.report.sigma));
    QVERIFY(std::abs(last[2].toDouble() - truth.ws.report.tomMax) <
            1e-9 * std::abs(truth.ws.report.tomMax));
    for (int i = 0; i < 4; ++i)
      QVERIFY(std::abs(last[3 + i].toDouble() - truth.ws.report.tom[i]) < 1e-8);
    double previous = -1.0;
    for (int row = 1; row < lines.size(); ++row) {
      const double time = lines[row].split(',')[0].toDouble();
      QVERIFY(time >= previous);
      previous = time;
    }
  }

  void malformedUrdfGivesAnErrorNotACrash() {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.urdf");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(
        "<robot name=\"broken\"><link name=\"base\"><visual><geometry><box size=\"1 "
        "1\"/></geometry></visual></link>");
    file.close();

    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    QVERIFY(!window.openModel(path, {}, true));
    QVERIFY2(window.lastError().contains("broken.urdf"), qPrintable(window.lastError()));
    // The paper robot stays open and usable.
    QCOMPARE(QString::fromStdString(window.document()->model().name()), QString("paper-wmm"));
    // With the dialog: it opens without blocking and names the file.
    QVERIFY(!window.openModel(path));
    QVERIFY(window.lastError().contains("broken.urdf"));

    const QString session = dir.filePath("bad-session.json");
    QFile sessionFile(session);
    QVERIFY(sessionFile.open(QIODevice::WriteOnly));
    sessionFile.write("{\"format\": \"tipover-studio-session\", \"model\": {\"urdf\": 3}}");
    sessionFile.close();
    QVERIFY(!window.openSession(session, true));
    QVERIFY2(window.lastError().contains("model.urdf"), qPrintable(window.lastError()));
  }
};

QTEST_MAIN(StudioWindowTest)
#include "test_gui_studio.moc"
