// The Explain overlay in the real window (Xvfb, the xcb platform, Mesa's software GL), teaching
// layout at 1280 × 720: View → Explain puts on the scene the arrows and the lever arm, and
// under the view the sentence. Checked against the core's report and the app layer: the
// resultant's arrow is the report's applied force at its COM, at the overlay's scale; the
// critical axis is TOM_max's; the lever arm is the force's moment about that axis (from the
// report's force, COM and the polygon) over the force across it; the weights are the bodies'
// m g; the sentence is explainSentence's and names the axis and its TOM.
#include <Eigen/Geometry>
#include <QAction>
#include <QStandardPaths>
#include <QTest>
#include <cmath>

#include "tipover/app/explain.hpp"
#include "tipover/app/report_content.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/teaching.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

// The arm stretched forward with 20 kg while braking at 3 m/s² (the near-tipping session).
State nearTipping(const StudioDocument& document) {
  State state = document.state();
  state.q << 0.0, 1.5707963267948966, -0.2, 0.0, 0.3, 0.0;
  state.platform.velocity = Vec3(0.3, 0.0, 0.0);
  state.platform.acceleration = Vec3(-3.0, 0.0, 0.0);
  state.payload.mass = 20.0;
  state.payload.com = Vec3(0.0, 0.0, 0.05);
  return state;
}

bool near(const Eigen::Vector3f& a, const Vec3& b, double tolerance) {
  return (a.cast<double>() - b).norm() <= tolerance;
}

}  // namespace

class ExplainTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void theOverlayDrawsTheReportsNumbersAndTheSentenceShows() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    QVERIFY(window.applyLayout("teaching"));
    window.resize(1280, 720);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    StudioDocument* document = window.document();
    document->setState(nearTipping(*document));
    QVERIFY(!document->scene().explain);
    QVERIFY(!window.explainCaption()->isVisible());

    window.setExplain(true);
    QVERIFY(window.findChild<QAction*>("explain")->isChecked());
    QVERIFY(document->scene().explain.has_value());
    const ExplainOverlay& overlay = *document->scene().explain;
    const Report& report = document->report();
    const Model& model = document->model();
    const State& state = document->state();
    const Pose mInWorld = vehicleInWorld(state.slope, state.heading);

    // The resultant: the report's applied force at its COM, drawn at the overlay's scale.
    QVERIFY(overlay.metresPerNewton > 0.0);
    QCOMPARE(overlay.metresPerNewton * overlay.newtonsPerTenCentimetres, 0.1);
    QVERIFY(near(overlay.resultant.from, mInWorld.apply(report.com), 1e-5));
    const Vec3 drawn = mInWorld.rotation * report.appliedForce * overlay.metresPerNewton;
    QVERIFY(near(overlay.resultant.to - overlay.resultant.from, drawn, 1e-5));
    QVERIFY(std::abs(overlay.resultant.newtons - report.appliedForce.norm()) < 1e-9);

    // The critical axis and the lever arm: the force's moment about it over the force across.
    const int axis = report.tomMaxAxis;
    QCOMPARE(overlay.axis, axis);
    const Vec2& p = model.polygon()[static_cast<std::size_t>(axis)];
    const Vec2& o2 = model.axisDirections()[static_cast<std::size_t>(axis)];
    const Vec3 o(o2.x(), o2.y(), 0.0);
    const Vec3& force = report.appliedForce;
    const double moment = o.dot((report.com - Vec3(p.x(), p.y(), 0.0)).cross(force));
    const double across = (force - force.dot(o) * o).norm();
    QVERIFY2(std::abs(overlay.leverArm - std::abs(moment) / across) < 1e-9,
             qPrintable(QString("%1 against %2").arg(overlay.leverArm).arg(moment / across)));
    QVERIFY(std::abs((overlay.leverOnResultant - overlay.leverOnAxis).norm() - overlay.leverArm) <
            1e-5);
    bool leverDrawn = false;
    for (const SceneLine& line : document->scene().lines)
      leverDrawn |= line.from == overlay.leverOnAxis && line.to == overlay.leverOnResultant;
    QVERIFY(leverDrawn);

    // Each body's weight m g, straight down in W, at the overlay's scale.
    double weights = 0.0;
    for (const SceneArrow& weight : overlay.weights) {
      const Eigen::Vector3f down = weight.to - weight.from;
      QVERIFY(std::abs(down.x()) < 1e-6 && std::abs(down.y()) < 1e-6);
      QVERIFY(std::abs(-down.z() - weight.newtons * overlay.metresPerNewton) < 1e-5);
      weights += weight.newtons;
    }
    QVERIFY(std::abs(weights - report.mass * 9.81) < 1e-6 * weights);
    QVERIFY(!overlay.inertial.empty());  // braking

    // The sentence under the view: the app layer's, naming the axis and its TOM.
    const Explanation explanation = explain(document->robot(), state, document->workspace());
    const QString sentence = QString::fromStdString(explainSentence(model, state, explanation));
    QTRY_VERIFY(window.explainCaption()->isVisible());
    QCOMPARE(window.explainCaption()->text(), sentence);
    QVERIFY(sentence.contains(QString::fromStdString(model.axisName(axis))));
    QVERIFY(sentence.contains(QString::fromStdString(reportNumber(-report.tom[axis], 1))));
    QVERIFY(sentence.contains("braking uses"));
    const QLabel* caption = window.explainCaption();
    QVERIFY(caption->heightForWidth(caption->width()) <= caption->height());
    QVERIFY(caption->geometry().top() >= window.robotView()->geometry().bottom());

    // Off again from the View menu.
    window.findChild<QAction*>("explain")->trigger();
    QVERIFY(!document->scene().explain);
    QVERIFY(!window.explainCaption()->isVisible());
  }
};

QTEST_MAIN(ExplainTest)
#include "test_gui_explain.moc"
