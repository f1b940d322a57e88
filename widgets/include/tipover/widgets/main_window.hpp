// Tipover Studio's main window: the 3D view in the middle, dockable panels around it (joints,
// motion and environment, support polygon, TOM bars, σ history, criteria, avoidance, the
// scenario timeline), files, scenarios and export in the menus, the core's evaluation time and the
// frame time in the status bar. It wires the panels to one StudioDocument and does little else.
#pragma once

#include <QImage>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

#include "tipover/app/robot.hpp"
#include "tipover/io/file_io.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/picture/report_pdf.hpp"
#include "tipover/scene/camera.hpp"

class QAction;
class QLabel;
class QMenu;

namespace tipover::studio {

class AvoidancePanel;
class CriteriaPanel;
class JointPanel;
class JointTorqueTable;
class MotionPanel;
class PolygonView;
class RobotView;
class ExplainCaption;
class StatusBanner;
class TipIllustration;
class SigmaHistory;
class StudioDocument;
class TimelinePanel;
class TomBarsChart;
struct ScenarioSource;

// A PNG export's size in pixels and the resolution written in its metadata; an empty size is
// the widget's own at the screen's resolution.
struct ImageSize {
  QSize pixels;
  int dpi = 96;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // `model` is a URDF path or a built-in model's name (paper-wmm). On failure a dialog names
  // the problem (unless quiet) and lastError() holds it; the open robot stays. A URDF without
  // wheels and without a profile is offered a base plate (BasePlateDialog; quiet: the
  // suggested plate is taken and basePlateAssumed() says so), written as a per-user profile
  // the robot is then opened with. Cancelling the offer leaves the open robot.
  bool openModel(const QString& model, const QString& profile = {}, bool quiet = false);
  // The same with the model options of the command line (tipover/app/robot.hpp): its package
  // paths are searched before the saved ones, and a base plate asked for is used as is.
  bool openRobot(const RobotRequest& request, bool quiet = false);
  bool openSession(const QString& path, bool quiet = false);
  bool saveSession(const QString& path);
  // Starts simulating a paper case, a scenario file or an auto-avoid run (on the document's
  // worker thread) and plays it when done; on failure, now or when simulate() finds it, a
  // dialog (unless quiet) and lastError() name the file and the problem, and what was shown
  // stays. True when the run started.
  bool runScenario(const ScenarioSource& source, bool quiet = false);
  bool openScenario(const QString& path, bool quiet = false);
  // The played scenario's whole history, as `tipover simulate --csv` writes it.
  bool exportScenarioCsv(const QString& path);
  bool exportHistoryCsv(const QString& path);
  bool exportReportJson(const QString& path);
  // which: "tom" or "sigma"; .png (laid out at size / (dpi / 96) and drawn at `size`) or .svg
  bool exportChart(const QString& which, const QString& path, const ImageSize& size = {});
  bool exportView(const QString& path, const ImageSize& size = {});  // the 3D view as PNG
  // The PDF report of the state shown (tipover report's; a played scenario's history with
  // the instant shown marked).
  bool exportReportPdf(const QString& path, ReportPage page = ReportPage::A4);
  // Where an export of `what` is offered: "<robot>_<what>_<yyyy-MM-dd_HHmm>.<extension>" in
  // the folder of the last export (QSettings "exports/folder"), else the user's documents.
  [[nodiscard]] QString defaultExportPath(const QString& what, const QString& extension) const;
  bool saveScreenshot(const QString& path);  // the whole window as PNG
  // The docks arranged as one of layoutNames(): "analysis" (every panel, fits 1280 × 720) or
  // "teaching" (a bigger 3D view, the polygon, the TOM bars and the timeline, larger type);
  // remembered for the next start. False for another name.
  bool applyLayout(const QString& name);
  [[nodiscard]] static QStringList layoutNames();
  [[nodiscard]] QString layoutName() const { return layoutName_; }
  [[nodiscard]] QString lastError() const { return lastError_; }
  // The system calls every file the window writes goes through (sessions, plate profiles,
  // CSV, JSON, PNG, SVG): a test injects a failure here.
  void setFileSystemCalls(const FileSystemCalls& calls) { fileSystemCalls_ = &calls; }

  [[nodiscard]] StudioDocument* document() const { return document_; }
  [[nodiscard]] JointPanel* jointPanel() const { return jointPanel_; }
  [[nodiscard]] MotionPanel* motionPanel() const { return motionPanel_; }
  [[nodiscard]] PolygonView* polygonView() const { return polygonView_; }
  [[nodiscard]] TomBarsChart* tomBars() const { return tomBars_; }
  [[nodiscard]] JointTorqueTable* jointTorques() const { return jointTorques_; }
  [[nodiscard]] SigmaHistory* sigmaHistory() const { return sigmaHistory_; }
  [[nodiscard]] CriteriaPanel* criteriaPanel() const { return criteriaPanel_; }
  [[nodiscard]] AvoidancePanel* avoidancePanel() const { return avoidancePanel_; }
  [[nodiscard]] RobotView* robotView() const { return robotView_; }
  [[nodiscard]] StatusBanner* statusBanner() const { return statusBanner_; }
  [[nodiscard]] ExplainCaption* explainCaption() const { return explainCaption_; }
  // The Explain overlay on the 3D view and its sentence under it (View → Explain).
  void setExplain(bool on);
  [[nodiscard]] TipIllustration* tipIllustration() const { return tipIllustration_; }
  [[nodiscard]] TimelinePanel* timeline() const { return timeline_; }

 signals:
  // A quiet openModel() stood a robot without wheels on the suggested base plate: one line.
  void basePlateAssumed(const QString& sentence);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildFileMenu();
  void buildEditMenu();  // undo, redo, the resets
  void buildScenarioMenu();
  void buildViewMenu();
  // A camera preset, undoable.
  void showCameraPreset(Camera::Preset preset, QString name);
  void buildDocks();
  void updateStatus();
  void onSimulationFinished();
  void updateTitle();
  void rememberRecent(const QString& path);
  void refreshRecentMenu();
  void fail(const QString& title, const QString& message, bool quiet);
  bool confirmDiscard();  // false: the user cancelled
  // The plate profile's path for a URDF without wheels (asked for unless quiet), or nothing
  // when cancelled or failed (lastError() says why).
  std::optional<QString> chooseBasePlate(const LoadOptions& options, const QString& loadProblem,
                                         bool quiet);
  bool saveFile(const QString& path, const QByteArray& data);
  bool savePng(const QImage& picture, const QString& path);

  void chooseModel();
  void chooseSession();
  void chooseScenario();
  bool saveSessionAs();
  bool saveCurrentSession();
  void editPackagePaths();
  void exportWithDialog(const QString& what);
  bool exportTo(const QString& what, const QString& path, const QString& filter);

  StudioDocument* document_;
  RobotView* robotView_;
  StatusBanner* statusBanner_ = nullptr;
  ExplainCaption* explainCaption_ = nullptr;
  QAction* explainAction_ = nullptr;
  QAction* bannerAction_ = nullptr;  // the teaching layout turns it on, the analysis one off
  TipIllustration* tipIllustration_ = nullptr;
  JointPanel* jointPanel_ = nullptr;
  MotionPanel* motionPanel_ = nullptr;
  PolygonView* polygonView_ = nullptr;
  TomBarsChart* tomBars_ = nullptr;
  JointTorqueTable* jointTorques_ = nullptr;
  SigmaHistory* sigmaHistory_ = nullptr;
  CriteriaPanel* criteriaPanel_ = nullptr;
  AvoidancePanel* avoidancePanel_ = nullptr;
  TimelinePanel* timeline_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QLabel* timing_ = nullptr;
  QLabel* warningsLabel_ = nullptr;
  static constexpr int kLayoutVersion = 4;  // 4: the side columns full height, the Model dock
  QByteArray defaultLayout_;
  QString layoutName_ = "analysis";
  QString sessionPath_;
  QString lastError_;
  const FileSystemCalls* fileSystemCalls_ = &realFileSystemCalls();
  bool quietRun_ = false;  // the run going on reports its failure without a dialog
};

}  // namespace tipover::studio
