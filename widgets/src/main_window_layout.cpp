// The main window's docks and its two layouts: "analysis" (every panel, arranged to fit a
// 1280 × 720 laptop screen: the side columns full height, panels tabbed, long panels in
// scroll areas) and "teaching" (a bigger 3D view, the polygon, the TOM bars and the timeline
// only, larger fonts).
#include <QApplication>
#include <QDockWidget>
#include <QScrollArea>
#include <QSettings>

#include "tipover/widgets/joint_torque_table.hpp"
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/map_panel.hpp"
#include "tipover/widgets/margins_panel.hpp"
#include "tipover/widgets/model_panel.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/timeline.hpp"

namespace tipover::studio {

namespace {

constexpr double kTeachingFontScale = 1.3;

QDockWidget* dock(QMainWindow* window, const QString& title, const QString& name, QWidget* content,
                  Qt::DockWidgetArea area, bool scroll = false) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name);
  if (scroll) {
    auto* area = new QScrollArea;
    area->setWidget(content);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    d->setWidget(area);
  } else {
    d->setWidget(content);
  }
  window->addDockWidget(area, d);
  return d;
}

}  // namespace

QStringList MainWindow::layoutNames() { return {"analysis", "teaching"}; }

void MainWindow::buildDocks() {
  jointPanel_ = new JointPanel(document_);
  connect(robotView_, &RobotView::jointsDragged, jointPanel_, &JointPanel::highlightJoints);
  motionPanel_ = new MotionPanel(document_);
  polygonView_ = new PolygonView(document_);
  tomBars_ = new TomBarsChart(document_);
  jointTorques_ = new JointTorqueTable(document_);
  sigmaHistory_ = new SigmaHistory(document_);
  criteriaPanel_ = new CriteriaPanel(document_);
  avoidancePanel_ = new AvoidancePanel(document_);
  timeline_ = new TimelinePanel(document_);
  connect(timeline_, &TimelinePanel::runRequested, this,
          [this](const ScenarioSource& source) { runScenario(source); });
  connect(timeline_, &TimelinePanel::openFileRequested, this, &MainWindow::chooseScenario);
  connect(avoidancePanel_, &AvoidancePanel::runRequested, this,
          [this](const ScenarioSource& source) { runScenario(source); });
  connect(avoidancePanel_, &AvoidancePanel::stopRequested, this, &MainWindow::stopAutoAvoid);
  connect(timeline_, &TimelinePanel::playingChanged, this, &MainWindow::showAutoAvoidActive);

  // The side columns take the whole height; the bottom area lies under the 3D view only.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  const auto left = Qt::LeftDockWidgetArea, right = Qt::RightDockWidgetArea,
             bottom = Qt::BottomDockWidgetArea;
  QDockWidget* joints = dock(this, tr("Arm joints"), "joints", jointPanel_, left, true);
  QDockWidget* motion =
      dock(this, tr("Motion and environment"), "motion", motionPanel_, left, true);
  QDockWidget* model = dock(this, tr("Model"), "model", new ModelPanel(document_), left, true);
  QDockWidget* polygon =
      dock(this, tr("Support polygon (from above)"), "polygon", polygonView_, right);
  QDockWidget* torques = dock(this, tr("Joint torques"), "jointTorques", jointTorques_, right);
  QDockWidget* bars = dock(this, tr("TOM bars"), "tomBars", tomBars_, right);
  QDockWidget* avoidance =
      dock(this, tr("Avoidance suggestion"), "avoidance", avoidancePanel_, right, true);
  QDockWidget* margins =
      dock(this, tr("Margins"), "margins", new MarginsPanel(document_), right, true);
  QDockWidget* map = dock(this, tr("Map"), "map", new MapPanel(document_), right, true);
  QDockWidget* timeline = dock(this, tr("Scenario and timeline"), "timeline", timeline_, bottom);
  QDockWidget* history = dock(this, tr("σ history"), "sigmaHistory", sigmaHistory_, bottom);
  QDockWidget* criteria =
      dock(this, tr("Criteria side by side"), "criteria", criteriaPanel_, bottom);
  tabifyDockWidget(joints, motion);
  tabifyDockWidget(motion, model);
  joints->raise();
  splitDockWidget(polygon, bars, Qt::Vertical);
  tabifyDockWidget(polygon, torques);
  polygon->raise();
  tabifyDockWidget(bars, avoidance);
  tabifyDockWidget(avoidance, margins);
  tabifyDockWidget(margins, map);
  bars->raise();
  splitDockWidget(timeline, history, Qt::Vertical);
  tabifyDockWidget(history, criteria);
  history->raise();
  resizeDocks({joints, polygon}, {330, 380}, Qt::Horizontal);
  resizeDocks({polygon, bars}, {300, 360}, Qt::Vertical);
}

bool MainWindow::applyLayout(const QString& name) {
  if (!layoutNames().contains(name)) return false;
  restoreState(defaultLayout_, kLayoutVersion);
  const bool teaching = name == "teaching";
  QFont font = QApplication::font();
  if (teaching) font.setPointSizeF(font.pointSizeF() * kTeachingFontScale);
  setFont(font);
  // The bars, their words and the 3D labels say what a class reads; the table of numbers would
  // take the bars' height in large type.
  tomBars_->setAxesTableVisible(!teaching);
  if (teaching) {
    // The picture and what a class reads off it: the polygon, the bars, the timeline.
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
      const QString id = d->objectName();
      if (id != "polygon" && id != "tomBars" && id != "timeline") d->hide();
    }
    // The timeline as low as it goes, the rest to the picture.
    QDockWidget* timeline = findChild<QDockWidget*>("timeline");
    resizeDocks({findChild<QDockWidget*>("polygon")}, {470}, Qt::Horizontal);
    resizeDocks({timeline}, {timeline->minimumSizeHint().height()}, Qt::Vertical);
  }
  // The status banner is the teaching layout's: large, at the top of the picture.
  if (bannerAction_ != nullptr) bannerAction_->setChecked(teaching);
  layoutName_ = name;
  QSettings().setValue("window/layout", name);
  return true;
}

}  // namespace tipover::studio
