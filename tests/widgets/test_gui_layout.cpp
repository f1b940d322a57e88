// Tipover Studio on a laptop screen: the window shown at 1280 × 720 with every dock of the
// analysis layout, each raised in turn. Checked from the widgets' geometry: the window's
// minimum size fits, no label's text is cut (a label is at least its size hint, or as tall as
// its wrapped text), no panel needs a horizontal scroll bar, and the polygon's labels stay
// inside the view without overlapping. The teaching layout shows fewer docks in larger type,
// and the status banner.
#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QLayout>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTest>
#include <QValueAxis>
#include <algorithm>

#include "tipover/widgets/chart_axes.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/teaching.hpp"

using namespace tipover::studio;

namespace {

constexpr QSize kLaptop(1280, 720);

// The labels of `root` shown on screen whose text does not fit them, one line each.
QStringList clippedLabels(const QWidget* root) {
  QStringList clipped;
  for (const QLabel* label : root->findChildren<QLabel*>()) {
    if (!label->isVisible() || label->text().isEmpty()) continue;
    const QSize need = label->sizeHint();
    const bool fits = label->wordWrap()
                          ? label->heightForWidth(label->width()) <= label->height()
                          : need.width() <= label->width() && need.height() <= label->height();
    if (!fits) {
      clipped << QString("'%1' is %2×%3, needs %4×%5")
                     .arg(label->text())
                     .arg(label->width())
                     .arg(label->height())
                     .arg(need.width())
                     .arg(need.height());
    }
  }
  return clipped;
}

// The docks shown in `window` that are given less height than their contents need: their
// layout then lays the contents over each other (a chart's legend under the text below it).
QStringList squeezedDocks(const QWidget* window) {
  QStringList squeezed;
  for (const QDockWidget* dock : window->findChildren<QDockWidget*>()) {
    const QWidget* contents = dock->widget();
    if (!dock->isVisible() || contents == nullptr || contents->layout() == nullptr) continue;
    const QLayout* layout = contents->layout();
    const int need = layout->hasHeightForWidth() ? layout->minimumHeightForWidth(contents->width())
                                                 : layout->minimumSize().height();
    if (need > contents->height())
      squeezed << QString("%1 is %2 px high, needs %3")
                      .arg(dock->objectName())
                      .arg(contents->height())
                      .arg(need);
  }
  return squeezed;
}

bool scrollsSideways(const QWidget* root) {
  const QList<QScrollArea*> areas = root->findChildren<QScrollArea*>();
  return std::any_of(areas.begin(), areas.end(), [](const QScrollArea* area) {
    return area->isVisible() && area->horizontalScrollBar()->isVisible();
  });
}

}  // namespace

class LayoutTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void everyDockFitsALaptopScreen() {
    MainWindow window;
    QVERIFY2(window.openModel("paper-wmm", {}, true), qPrintable(window.lastError()));
    QVERIFY(window.applyLayout("analysis"));
    window.resize(kLaptop);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QSize minimum = window.minimumSizeHint().expandedTo(window.minimumSize());
    QVERIFY2(minimum.width() <= kLaptop.width() && minimum.height() <= kLaptop.height(),
             qPrintable(QString("minimum %1×%2").arg(minimum.width()).arg(minimum.height())));
    QCOMPARE(window.size(), kLaptop);

    const QList<QDockWidget*> docks = window.findChildren<QDockWidget*>();
    QVERIFY(docks.size() >= 12);
    QVERIFY(window.findChild<QDockWidget*>("model") != nullptr);
    for (QDockWidget* dock : docks) {
      QVERIFY2(!dock->isHidden(), qPrintable(dock->objectName()));
      dock->raise();
      QTest::qWait(20);
      QVERIFY2(dock->isVisible(), qPrintable(dock->objectName()));
      const QStringList clipped = clippedLabels(dock);
      QVERIFY2(clipped.isEmpty(), qPrintable(dock->objectName() + ": " + clipped.join("; ")));
      QVERIFY2(!scrollsSideways(dock), qPrintable(dock->objectName() + " scrolls sideways"));
    }
    const QStringList status = clippedLabels(&window);
    QVERIFY2(status.isEmpty(), qPrintable(status.join("; ")));
    const QStringList squeezed = squeezedDocks(&window);
    QVERIFY2(squeezed.isEmpty(), qPrintable(squeezed.join("; ")));

    // The polygon's axis and force labels: inside the view, none on another.
    window.findChild<QDockWidget*>("polygon")->raise();
    QTest::qWait(20);
    const QList<QRectF> boxes = window.polygonView()->labelBoxes();
    QVERIFY(boxes.size() >= 8);
    const QRectF inside = QRectF(window.polygonView()->rect());
    for (int i = 0; i < boxes.size(); ++i) {
      QVERIFY2(inside.contains(boxes[i]), qPrintable(QString("label %1 leaves the view").arg(i)));
      for (int j = i + 1; j < boxes.size(); ++j)
        QVERIFY2(!boxes[i].intersects(boxes[j]),
                 qPrintable(QString("labels %1, %2").arg(i).arg(j)));
    }
  }

  void teachingShowsFewerDocksInLargerType() {
    MainWindow window;
    QVERIFY(window.openModel("paper-wmm", {}, true));
    window.resize(kLaptop);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const qreal analysisPoints = window.font().pointSizeF();
    const int analysisViewWidth = window.robotView()->width();
    QVERIFY(window.applyLayout("teaching"));
    QTest::qWait(20);
    QCOMPARE(window.layoutName(), QString("teaching"));
    QVERIFY(window.font().pointSizeF() > 1.2 * analysisPoints);
    int shown = 0;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) shown += dock->isHidden() ? 0 : 1;
    QCOMPARE(shown, 3);
    QVERIFY(window.robotView()->width() > analysisViewWidth);
    // The teaching layout shows the status banner (and checks its View menu entry).
    QVERIFY(window.statusBanner()->isVisible());
    QVERIFY(window.findChild<QAction*>("statusBanner")->isChecked());
    const QStringList clipped = clippedLabels(&window);
    QVERIFY2(clipped.isEmpty(), qPrintable(clipped.join("; ")));
    const QStringList squeezed = squeezedDocks(&window);
    QVERIFY2(squeezed.isEmpty(), qPrintable(squeezed.join("; ")));
    QVERIFY(!window.applyLayout("nonsense"));
    QCOMPARE(window.layoutName(), QString("teaching"));
    QVERIFY(window.applyLayout("analysis"));
    QCOMPARE(window.font().pointSizeF(), analysisPoints);
    QVERIFY(!window.statusBanner()->isVisible());
  }

  // Round steps of 1, 2 or 5 × 10^k, the fewest that cover the range in five intervals.
  void niceRangesAreRoundMultiples() {
    const auto check = [](double low, double high, double wantLow, double wantHigh,
                          double wantStep) {
      const NiceRange r = niceRange(low, high, 5);
      QVERIFY2(std::abs(r.low - wantLow) < 1e-9 && std::abs(r.high - wantHigh) < 1e-9 &&
                   std::abs(r.step - wantStep) < 1e-12,
               qPrintable(QString("%1..%2 step %3").arg(r.low).arg(r.high).arg(r.step)));
      QVERIFY(r.intervals <= 5);
      QCOMPARE(r.intervals, static_cast<int>(std::lround((r.high - r.low) / r.step)));
    };
    check(-616.3, 0.0, -800.0, 0.0, 200.0);       // the TOM bars at q0, TOM_1 = 0
    check(-328.4, -273.1, -340.0, -260.0, 20.0);  // the σ history's odd −273 / −328
    check(0.0, 2.0, 0.0, 2.0, 0.5);
    check(0.0, 0.3, 0.0, 0.3, 0.1);
    check(5.0, 5.0, 4.5, 5.5, 0.5);  // an empty range widened
    QValueAxis axis;
    setNiceRange(&axis, -616.3, 0.0);
    QCOMPARE(axis.min(), -800.0);
    QCOMPARE(axis.tickCount(), 5);
    QCOMPARE(axis.labelFormat(), QString("%.0f"));
  }
};

QTEST_MAIN(LayoutTest)
#include "test_gui_layout.moc"
