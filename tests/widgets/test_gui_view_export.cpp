// The 3D view's PNG export drawn afresh at the chosen size (Xvfb, the xcb platform, Mesa's
// software GL): at 3840 × 1200, a shape unlike the widget's, the file has that size, and the
// picture is the camera's at that shape, not the widget's frame stretched: the COM's dark
// marker lies where the camera projects the COM for 3840 × 1200 and is round (a stretched frame
// would make it twice as wide as high), and the arm's links are drawn where they project.
#include <QImage>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/studio_document.hpp"

using namespace tipover;
using namespace tipover::studio;

namespace {

constexpr QRgb kClearColor = 0xffedf0f5;  // the renderer's background, (0.93, 0.94, 0.96)

bool isDark(QRgb pixel) { return qRed(pixel) < 90 && qGreen(pixel) < 90 && qBlue(pixel) < 90; }

// The largest difference of one channel from the background.
int fromClear(QRgb pixel) {
  return std::max({std::abs(qRed(pixel) - qRed(kClearColor)),
                   std::abs(qGreen(pixel) - qGreen(kClearColor)),
                   std::abs(qBlue(pixel) - qBlue(kClearColor))});
}

}  // namespace

class ViewExportTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void theViewIsRenderedAtTheChosenSize() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    window.resize(1280, 720);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    RobotView* view = window.robotView();
    QVERIFY2(view->rendererProblem().isEmpty(), qPrintable(view->rendererProblem()));
    QTRY_VERIFY(view->lastFrameMilliseconds() > 0.0);

    const QSize pixels(3840, 1200);
    QVERIFY(std::abs(static_cast<double>(pixels.width()) / pixels.height() -
                     static_cast<double>(view->width()) / view->height()) > 0.5);
    QTemporaryDir dir;
    const QString path = dir.filePath("view.png");
    QVERIFY2(window.exportView(path, ImageSize{pixels, 192}), qPrintable(window.lastError()));
    const QImage image(path);
    QCOMPARE(image.size(), pixels);
    QCOMPARE(image.dotsPerMeterX(), static_cast<int>(std::lround(192 / 0.0254)));

    const Scene& scene = window.document()->scene();
    const Camera& camera = view->camera();
    const auto com = camera.project(scene.com, pixels.width(), pixels.height());
    QVERIFY(com.has_value());
    const QPoint at(static_cast<int>(std::lround(com->x())),
                    static_cast<int>(std::lround(com->y())));
    QVERIFY2(
        isDark(image.pixel(at)),
        qPrintable(
            QString("COM at %1, %2: #%3").arg(at.x()).arg(at.y()).arg(image.pixel(at), 8, 16)));
    // Round, as drawn at this shape: the widget's frame stretched would make it an ellipse,
    // wider by the ratio of the two shapes' aspects (checked to be well above 1).
    const double stretch = (static_cast<double>(pixels.width()) / pixels.height()) /
                           (static_cast<double>(view->width()) / view->height());
    QVERIFY(stretch > 1.5);
    const auto darkRun = [&image, at](int dx, int dy) {
      int n = 0;
      while (isDark(image.pixel(at.x() + (n + 1) * dx, at.y() + (n + 1) * dy))) ++n;
      return n;
    };
    const int left = darkRun(-1, 0);
    const int up = darkRun(0, -1);  // the plumb line runs down from it
    QVERIFY2(up >= 5 && std::abs(static_cast<double>(left) / up - 1.0) < 0.25,
             qPrintable(QString("the COM's marker %1 px to the left, %2 px up").arg(left).arg(up)));

    // Each arm link's shapes drawn where they project: not the background.
    int links = 0;
    for (const SceneShape& shape : scene.shapes) {
      if (shape.link.rfind("arm_link", 0) != 0) continue;
      const auto centre =
          camera.project(shape.transform.topRightCorner<3, 1>(), pixels.width(), pixels.height());
      if (!centre || centre->x() < 0 || centre->y() < 0 || centre->x() >= pixels.width() ||
          centre->y() >= pixels.height())
        continue;
      ++links;
      const QRgb pixel = image.pixel(static_cast<int>(centre->x()), static_cast<int>(centre->y()));
      QVERIFY2(fromClear(pixel) > 30, qPrintable(QString::fromStdString(shape.link)));
    }
    QVERIFY(links >= 3);
  }
};

QTEST_MAIN(ViewExportTest)
#include "test_gui_view_export.moc"
