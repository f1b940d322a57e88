// A 3D drag on the paper robot's forearm, sent as mouse events to the RobotView: the grabbed
// point follows the mouse down by the joints from the platform to the forearm (dragStep), the
// elbow (joint_3) turning more than the roll (joint_4), the wrist untouched; the joint panel
// marks the joints that move while the drag lasts and clears them after. The core's joint
// values are read back from the document. Run offscreen and, when xvfb-run is there, on Xvfb.
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QMouseEvent>
#include <QTest>
#include <cmath>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

void send(QWidget* widget, QEvent::Type type, const QPointF& at, Qt::MouseButtons buttons) {
  QMouseEvent event(type, at, widget->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(widget, &event);
}

}  // namespace

class DragTest : public QObject {
  Q_OBJECT

 private slots:
  void draggingTheForearmDownTurnsTheElbow() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    // On a display (xcb: Xvfb, Mesa's software GL) the window is shown; the offscreen platform
    // has no GL for the view, so there the hidden view is only sized.
    if (QGuiApplication::platformName() == "xcb") {
      window.resize(1400, 900);
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
    } else {
      window.robotView()->resize(900, 700);
    }
    StudioDocument* document = window.document();
    // Half stretched: at q0 the elbow sits at its lower limit and cannot lower the forearm.
    State state = document->state();
    state.q << 0.26, 1.05, -1.05, 0.0, 0.52, 0.0;
    document->setState(state);
    RobotView* view = window.robotView();
    Eigen::Vector3f forearm = Eigen::Vector3f::Zero();
    for (const SceneShape& shape : document->scene().shapes)
      if (shape.link == "arm_link_4") forearm = shape.transform.topRightCorner<3, 1>();
    QVERIFY(!forearm.isZero());
    const auto at = view->camera().project(forearm, view->width(), view->height());
    QVERIFY(at.has_value());
    const QPointF start(at->x(), at->y());

    send(view, QEvent::MouseButtonPress, start, Qt::LeftButton);
    for (int dy = 4; dy <= 60; dy += 4)
      send(view, QEvent::MouseMove, start + QPointF(0, dy), Qt::LeftButton);
    const Eigen::VectorXd q = document->state().q;
    JointPanel* panel = window.jointPanel();
    QVERIFY(!panel->positionBox(2)->styleSheet().isEmpty());  // the elbow is marked
    QVERIFY(panel->positionBox(5)->styleSheet().isEmpty());   // the wrist is not
    // TIPOVER_DRAG_SCREENSHOT=FILE.png: the window mid-drag, to look at.
    if (const QString shot = qEnvironmentVariable("TIPOVER_DRAG_SCREENSHOT"); !shot.isEmpty())
      QVERIFY(window.saveScreenshot(shot));
    send(view, QEvent::MouseButtonRelease, start + QPointF(0, 60), Qt::NoButton);
    QVERIFY(panel->positionBox(2)->styleSheet().isEmpty());

    const Eigen::VectorXd dq = q - state.q;
    qInfo("dq after a 60 px drag down: %s", qPrintable(QString("%1 %2 %3 %4 %5 %6")
                                                           .arg(dq[0], 0, 'f', 4)
                                                           .arg(dq[1], 0, 'f', 4)
                                                           .arg(dq[2], 0, 'f', 4)
                                                           .arg(dq[3], 0, 'f', 4)
                                                           .arg(dq[4], 0, 'f', 4)
                                                           .arg(dq[5], 0, 'f', 4)));
    QVERIFY(std::abs(dq[2]) > 0.01);
    QVERIFY(std::abs(dq[2]) > std::abs(dq[3]));
    QCOMPARE(dq[4], 0.0);
    QCOMPARE(dq[5], 0.0);
    // The forearm went down in the picture: its centre is lower on the screen.
    Eigen::Vector3f moved = Eigen::Vector3f::Zero();
    for (const SceneShape& shape : document->scene().shapes)
      if (shape.link == "arm_link_4") moved = shape.transform.topRightCorner<3, 1>();
    QVERIFY(moved.z() < forearm.z() - 0.02);
  }
};

QTEST_MAIN(DragTest)
#include "test_gui_drag.moc"
