// The Margins and Map panels on the offscreen platform, against the core: the margins panel
// says the core's margins for the state, and the payload it says moves TOM_max onto TOM_2
// (evaluated here); a map computed in the panel on its worker thread equals the core's sweep
// of the same spec, cell for cell; a click on a cell sets the studio's state to that cell's;
// the workspace map colours the ground of the 3D view's scene.
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <cmath>

#include "tipover/app/margin_words.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/core/sweep.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/map_panel.hpp"
#include "tipover/widgets/margins_panel.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

class MapsPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void theMarginsPanelSaysTheCoresMargins() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    auto* panel = window.findChild<MarginsPanel*>();
    QVERIFY(panel != nullptr);
    document->setJointPosition(1, 60.0 * kPi / 180.0);
    document->setHeading(kPi);
    document->setPlatformVelocity(Vec3(0.3, 0.0, 0.0));

    const Model& model = document->model();
    const Parameters& parameters = document->parameters();
    const MarginOptions options;
    MarginWorkspace ws = makeMarginWorkspace(model, options);
    const Margins& m = computeMargins(model, parameters, document->state(), options, ws);
    QTRY_VERIFY(panel->lines().size() == kMarginSentenceCount + 1 &&
                panel->lines()[0] == QString::fromStdString(marginsHeadline(model, m)));
    const QStringList lines = panel->lines();
    const std::vector<MarginSentence> said = marginSentences(model, document->state(), options, m);
    for (int k = 0; k < kMarginSentenceCount; ++k)
      QCOMPARE(lines[k + 1], QString::fromStdString(said[static_cast<std::size_t>(k)].quantity +
                                                    ": " + said[static_cast<std::size_t>(k)].text));

    // The acceleration the panel says (to its printed digits) brings TOM_max to TOM_1.
    const Margin& margin = m.accelerationForward[1];
    QVERIFY2(margin.status == MarginStatus::Bounded, qPrintable(lines.join("\n")));
    QVERIFY2(lines[3].startsWith("Accelerating (dv_x/dt): "), qPrintable(lines[3]));
    const QString said3 = lines[3].section("; ", 1, 1);  // "up to +7.85 m/s² before stop (TOA43)"
    const QString value = said3.section("up to ", 1).section(" m/s", 0, 0);
    QVERIFY2(
        said3.endsWith("before stop (" + QString::fromStdString(model.axisName(margin.axis)) + ")"),
        qPrintable(said3));
    State moved = document->state();
    moved.platform.acceleration.x() = value.toDouble();
    Workspace evaluation = makeWorkspace(model);
    const double tomMax = evaluate(model, parameters, moved, evaluation).tomMax;
    const int decimals = value.contains('.') ? int(value.size() - value.indexOf('.') - 1) : 0;
    const double slope = std::abs((m.thresholds[1] - m.tomMax) / margin.change);
    QVERIFY2(std::abs(tomMax - m.thresholds[1]) <= slope * std::pow(10.0, -decimals),
             qPrintable(QString("dv_x/dt %1: TOM_max %2, TOM_1 %3")
                            .arg(value)
                            .arg(tomMax)
                            .arg(m.thresholds[1])));
    // An unbounded margin is said as such.
    QVERIFY(m.payloadMass[2].status != MarginStatus::Unbounded ||
            lines[1].contains("unbounded before tipping (none up to 10000 kg)"));
    // The polar plot labels the core's worst heading for the first threshold still ahead.
    int t = 0;
    while (t < 2 && m.worstSlope[static_cast<std::size_t>(t)].status != MarginStatus::Bounded) ++t;
    const Margin& worst = m.worstSlope[static_cast<std::size_t>(t)];
    QVERIFY(worst.status == MarginStatus::Bounded);
    QVERIFY2(panel->plot()->worstLabel().contains(
                 QString::fromStdString(marginNumber(worst.value * 180.0 / kPi)) + "° slope"),
             qPrintable(panel->plot()->worstLabel()));
  }

  void aMapInThePanelIsTheCoresSweepAndACellClickSetsItsState() {
    // The panel on its own, shown (the window's 3D view needs a display).
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    MapPanel shownPanel(document);
    shownPanel.resize(700, 800);
    shownPanel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&shownPanel));
    MapPanel* panel = &shownPanel;
    panel->setAxis(0, {"tool_x", "", -0.6, 0.9, 24});
    panel->setAxis(1, {"tool_z", "", 0.0, 0.9, 18});
    QSignalSpy finished(panel, &MapPanel::mapFinished);
    panel->compute();
    QVERIFY(panel->isComputing());
    QVERIFY(finished.wait(30000));
    QVERIFY(panel->spec().has_value());
    const MapSpec& spec = *panel->spec();
    QCOMPARE(panel->cellsDone(), cellCount(spec.sweep));

    // The core's sweep of the same spec, at once on one thread.
    const Model& model = document->model();
    SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec.sweep));
    QVERIFY(runSweep(model, document->parameters(), spec.sweep, 1, result));
    const HeatMap& shown = panel->view()->map();
    long reached = 0;
    for (long c = 0; c < result.count; ++c) {
      const auto s = static_cast<std::size_t>(c);
      if (result.reached[s] == 0) {
        QVERIFY(std::isnan(shown.values[s]));
        continue;
      }
      ++reached;
      QCOMPARE(shown.values[s], result.tomMax[s]);
    }
    QVERIFY(reached > 50);

    // A click on a reached cell: the state becomes that cell's, the tool on the cell's target.
    long cell = -1;
    for (long c = result.count - 1; c >= 0 && cell < 0; --c)
      if (result.reached[static_cast<std::size_t>(c)] != 0 && c % 24 > 3) cell = c;
    QVERIFY(cell >= 0);
    const auto i = static_cast<std::size_t>(cell % 24), j = static_cast<std::size_t>(cell / 24);
    QTest::mouseClick(panel->view(), Qt::LeftButton, {}, panel->view()->cellCentre(i, j).toPoint());
    for (int k = 0; k < model.jointCount(); ++k)
      QCOMPARE(document->state().q[k], result.q(k, cell));
    QCOMPARE(document->report().tomMax, result.tomMax[static_cast<std::size_t>(cell)]);
    // The current state is marked on its cell.
    QVERIFY(panel->view()->map().marked);
    QVERIFY(std::abs(panel->view()->map().markX - spec.layout.axes[0].values[i]) < 1e-5);
    QVERIFY(std::abs(panel->view()->map().markY - spec.layout.axes[1].values[j]) < 1e-5);
  }

  void aPanelMapCanBeCancelledAndBadAxesAreOneLine() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    auto* panel = window.findChild<MapPanel*>();
    panel->setAxis(0, {"tool_x", "", -0.6, 0.9, 300});
    panel->setAxis(1, {"tool_y", "", -0.75, 0.75, 300});
    QSignalSpy finished(panel, &MapPanel::mapFinished);
    panel->compute();
    QVERIFY(panel->isComputing());
    panel->cancel();
    QVERIFY(!panel->isComputing());
    QTest::qWait(500);
    QCOMPARE(finished.count(), 0);
    QVERIFY(panel->status().startsWith("Cancelled"));

    panel->setAxis(0, {"payload_mass", "", 10.0, 5.0, 5});
    panel->setAxis(1, {"", "", 0, 1, 2});
    panel->compute();
    QVERIFY(!panel->isComputing());
    QVERIFY2(panel->status().contains("axes[0]"), qPrintable(panel->status()));
    QVERIFY(!panel->status().contains('\n'));
  }

  void theWorkspaceMapColoursTheGround() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    StudioDocument* document = window.document();
    auto* panel = window.findChild<MapPanel*>();
    QSignalSpy finished(panel, &MapPanel::workspaceMapFinished);
    panel->computeWorkspaceMap(0.7, 10.0, 20);
    QVERIFY2(panel->workspaceSpec().has_value(),
             qPrintable(panel->findChildren<QLabel*>().back()->text()));
    QVERIFY(finished.wait(30000));
    const MapSpec& spec = *panel->workspaceSpec();
    QCOMPARE(spec.sweep.base.payload.mass, 10.0);
    const Model& model = document->model();
    SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec.sweep));
    QVERIFY(runSweep(model, document->parameters(), spec.sweep, 1, result));
    long reached = 0;
    for (long c = 0; c < result.count; ++c) {
      reached += result.reached[static_cast<std::size_t>(c)];
      if (result.reached[static_cast<std::size_t>(c)] != 0)
        QCOMPARE(panel->workspaceTomMax()[static_cast<std::size_t>(c)],
                 result.tomMax[static_cast<std::size_t>(c)]);
    }
    // One quad per reached cell, on the ground plane (flat ground: z_W = 0).
    const Scene& scene = document->scene();
    QCOMPARE(static_cast<long>(scene.groundMapColors.size()), reached);
    QCOMPARE(static_cast<long>(scene.groundMapCorners.size()), 4 * reached);
    for (const Eigen::Vector3f& corner : scene.groundMapCorners)
      QVERIFY(std::abs(corner.z()) < 1e-6f);
  }
};

QTEST_MAIN(MapsPanelTest)
#include "test_gui_maps.moc"
