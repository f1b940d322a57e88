// The joint panel and the joint-torque view with a kinematic tree (the dual-arm robot: torso,
// two 7-DoF arms, a head), on the offscreen platform: one slider per state joint, grouped as
// the app layer chains them, wired to the document's state; the torques the core computes for
// that state, evaluated here with a workspace of our own.
#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QScrollArea>
#include <QScrollBar>
#include <QSet>
#include <QSlider>
#include <QStandardPaths>
#include <QTest>
#include <QToolButton>
#include <cmath>

#include "tipover/app/robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/widgets/joint_torque_table.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {
constexpr double kPi = 3.14159265358979323846;
const QString kDualArm = QStringLiteral(TIPOVER_TEST_MODELS_DIR "/trees/dual_arm.urdf");
// The torso, 2 × 7 arm joints, the head's pan and tilt, one finger per gripper (the rest mimic).
constexpr int kDualArmStateJoints = 19;

// The chain whose first joint is `name`, or -1.
int chainNamed(const std::vector<JointChain>& chains, const std::string& name) {
  for (std::size_t c = 0; c < chains.size(); ++c)
    if (chains[c].name == name) return static_cast<int>(c);
  return -1;
}
}  // namespace

class JointGroupsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void oneSliderPerStateJointInTheChainsGroups() {
    MainWindow window;
    QVERIFY2(window.openModel(kDualArm, {}, true), qPrintable(window.lastError()));
    const Model& model = window.document()->model();
    // The panel on its own in a scroll area as wide as the dock (the window's 3D view needs a
    // display).
    QScrollArea scroll;
    auto* panel = new JointPanel(window.document());
    scroll.setWidget(panel);
    scroll.setWidgetResizable(true);
    scroll.resize(380, 700);
    scroll.show();
    QVERIFY(QTest::qWaitForWindowExposed(&scroll));
    QCOMPARE(model.jointCount(), kDualArmStateJoints);
    QCOMPARE(panel->findChildren<QSlider*>().size(), kDualArmStateJoints);

    const std::vector<JointChain> chains = jointChains(model);
    QVERIFY(chains.size() > 1);
    QCOMPARE(panel->groupCount(), static_cast<int>(chains.size()));
    for (int g = 0; g < panel->groupCount(); ++g) {
      const JointChain& chain = chains[static_cast<std::size_t>(g)];
      QCOMPARE(panel->groupHeader(g)->text(), QString::fromStdString(chain.name));
      QSet<QSlider*> expected;
      for (int j : chain.joints) expected.insert(panel->slider(j));
      const QList<QSlider*> shown = panel->groupBody(g)->findChildren<QSlider*>();
      QCOMPARE(QSet<QSlider*>(shown.begin(), shown.end()), expected);
      // Collapsing a group hides its sliders.
      panel->groupHeader(g)->setChecked(false);
      QVERIFY(!panel->groupBody(g)->isVisible());
      panel->groupHeader(g)->setChecked(true);
    }

    // Every position box stays inside the dock's visible width: long names are elided, and
    // the rows scroll instead of growing the panel.
    QApplication::processEvents();
    QVERIFY(scroll.verticalScrollBar()->isVisible());
    for (int j = 0; j < model.jointCount(); ++j) {
      QDoubleSpinBox* box = panel->positionBox(j);
      const QPoint right = box->mapTo(scroll.viewport(), QPoint(box->width(), 0));
      QVERIFY2(right.x() <= scroll.viewport()->width(),
               qPrintable(QString::fromStdString(model.joints()[j].name)));
    }
  }

  void aSliderOfTheSecondArmMovesThatJointAndTheTorquesFollow() {
    MainWindow window;
    QVERIFY2(window.openModel(kDualArm, {}, true), qPrintable(window.lastError()));
    StudioDocument* document = window.document();
    const Model& model = document->model();
    const std::vector<JointChain> chains = jointChains(model);
    const int right = chainNamed(chains, "right_shoulder_pan_joint");
    QVERIFY(right >= 0);
    // The seven arm joints, then the gripper's finger the others mimic.
    QCOMPARE(static_cast<int>(chains[static_cast<std::size_t>(right)].joints.size()), 8);
    const int lift = chains[static_cast<std::size_t>(right)].joints[1];
    QCOMPARE(model.joints()[lift].name, std::string("right_shoulder_lift_joint"));

    const State before = document->state();
    window.jointPanel()->slider(lift)->setValue(450);  // 45.0° in 0.1° steps
    const State& after = document->state();
    QVERIFY(std::abs(after.q[lift] - 45.0 * kPi / 180.0) < 1e-12);
    for (int j = 0; j < model.jointCount(); ++j)
      if (j != lift) QCOMPARE(after.q[j], before.q[j]);
    QCOMPARE(window.jointPanel()->positionBox(lift)->value(), 45.0);

    // A drag's cost: each slider step evaluates, shows the panels' values and the torques.
    QElapsedTimer clock;
    clock.start();
    constexpr int kSteps = 200;
    for (int k = 0; k < kSteps; ++k) window.jointPanel()->slider(lift)->setValue(450 - k % 2);
    qInfo("one slider step of the dual-arm robot: %.0f µs",
          static_cast<double>(clock.nsecsElapsed()) / 1e3 / kSteps);
    window.jointPanel()->slider(lift)->setValue(450);

    // The torque view shows what the core computes for that state.
    Workspace ws = makeWorkspace(model);
    evaluate(model, document->parameters(), after, ws);
    JointTorqueTable* table = window.jointTorques();
    QCOMPARE(table->rowCount(), model.jointCount());
    for (int j = 0; j < model.jointCount(); ++j) {
      const double tau = ws.report.jointTorque[static_cast<std::size_t>(j)];
      QVERIFY2(std::abs(table->torqueShown(j) - tau) <= 1e-9 * (1.0 + std::abs(tau)),
               qPrintable(QString::fromStdString(model.joints()[j].name)));
      QCOMPARE(table->item(j, JointTorqueTable::JointColumn)->text(),
               QString::fromStdString(model.joints()[j].name));
    }
    // Raising the right arm loads its shoulder: the view moved off the initial state's value.
    Workspace rest = makeWorkspace(model);
    evaluate(model, document->parameters(), before, rest);
    QVERIFY(std::abs(rest.report.jointTorque[static_cast<std::size_t>(lift)] -
                     table->torqueShown(lift)) > 1e-6);
  }
};

QTEST_MAIN(JointGroupsTest)
#include "test_gui_joints.moc"
