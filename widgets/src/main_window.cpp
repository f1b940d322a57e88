#include "tipover/widgets/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QBuffer>
#include <QChart>
#include <QChartView>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QSvgGenerator>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

#include "tipover/app/robot.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/io/file_io.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/render/mesh_library.hpp"
#include "tipover/widgets/base_plate.hpp"
#include "tipover/widgets/edit_commands.hpp"
#include "tipover/widgets/joint_torque_table.hpp"
#include "tipover/widgets/map_panel.hpp"
#include "tipover/widgets/margins_panel.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/session.hpp"
#include "tipover/widgets/sigma_history.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/teaching.hpp"
#include "tipover/widgets/timeline.hpp"

namespace tipover::studio {

namespace {

constexpr int kMaxRecentFiles = 8;

QString packagePathsKey() { return QStringLiteral("packagePaths"); }

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      document_(new StudioDocument(this)),
      robotView_(new RobotView(document_)) {
  // The 3D view, and under it the Explain overlay's sentence while the overlay is on.
  auto* central = new QWidget;
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  column->addWidget(robotView_, 1);
  explainCaption_ = new ExplainCaption(document_);
  column->addWidget(explainCaption_);
  setCentralWidget(central);
  statusBanner_ = new StatusBanner(document_, robotView_);
  statusBanner_->hide();
  tipIllustration_ = new TipIllustration(document_, this);
  robotView_->setTipIllustration(tipIllustration_);
  setDockNestingEnabled(true);
  buildDocks();
  buildMenus();

  timing_ = new QLabel;
  timing_->setToolTip(
      tr("Core evaluation time (evaluate + avoidance suggestion + scene) for the last change, "
         "and the time the 3D view took to draw its last frame."));
  warningsLabel_ = new QLabel;
  statusBar()->addPermanentWidget(new SimulationProgress(document_));
  statusBar()->addPermanentWidget(warningsLabel_);
  statusBar()->addPermanentWidget(timing_);
  connect(document_, &StudioDocument::evaluated, this, &MainWindow::updateStatus);
  connect(robotView_, &RobotView::frameRendered, this, &MainWindow::updateStatus);
  connect(document_, &StudioDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_, &StudioDocument::robotChanged, this, &MainWindow::updateTitle);
  connect(document_, &StudioDocument::simulationFinished, this, &MainWindow::onSimulationFinished);
  connect(document_, &StudioDocument::simulationFailed, this, [this](const QString& problem) {
    fail(tr("Cannot run the scenario"), problem, quietRun_);
  });

  // Roomy on a big screen, never bigger than the screen.
  const QSize room = screen()->availableGeometry().size();
  resize(std::min(1500, room.width()), std::min(950, room.height()));
  defaultLayout_ = saveState(kLayoutVersion);
  QSettings settings;
  applyLayout(settings.value("window/layout", "analysis").toString());
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray(), kLayoutVersion);
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  buildFileMenu();
  buildEditMenu();
  buildScenarioMenu();
  buildViewMenu();
}

void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open URDF…"), QKeySequence::Open, this, &MainWindow::chooseModel);
  file->addAction(tr("Open &built-in paper robot"), this, [this] { openModel("paper-wmm"); });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  refreshRecentMenu();
  file->addSeparator();
  file->addAction(tr("Open &session…"), this, &MainWindow::chooseSession);
  file->addAction(tr("&Save session"), QKeySequence::Save, this, &MainWindow::saveCurrentSession);
  file->addAction(tr("Save session &as…"), QKeySequence::SaveAs, this, &MainWindow::saveSessionAs);
  file->addSeparator();
  QMenu* exports = file->addMenu(tr("&Export"));
  exports->addAction(tr("3D view as PNG…"), this, [this] { exportWithDialog("view"); });
  exports->addAction(tr("TOM bars as PNG or SVG…"), this, [this] { exportWithDialog("tom"); });
  exports->addAction(tr("σ history chart as PNG or SVG…"), this,
                     [this] { exportWithDialog("sigma"); });
  exports->addAction(tr("σ history as CSV…"), this, [this] { exportWithDialog("csv"); });
  exports->addAction(tr("Played scenario as CSV…"), this, [this] { exportWithDialog("scenario"); });
  exports->addAction(tr("Report as JSON…"), this, [this] { exportWithDialog("report"); });
  file->addAction(tr("&Report…"), this, [this] { exportWithDialog("pdf"); });
  file->addSeparator();
  file->addAction(tr("Package search paths…"), this, &MainWindow::editPackagePaths);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildScenarioMenu() {
  QMenu* scenario = menuBar()->addMenu(tr("&Scenario"));
  scenario->addAction(tr("&Paper case…"), this, [this] {
    QDockWidget* d = findChild<QDockWidget*>("timeline");
    d->show();
    d->raise();
    timeline_->setFocus();
  });
  scenario->addAction(tr("Run the &selected paper case"), this,
                      [this] { runScenario(timeline_->selectedPaperCase()); });
  scenario->addAction(tr("&Open scenario file…"), this, &MainWindow::chooseScenario);
  scenario->addSeparator();
  scenario->addAction(tr("Play / &pause"), this,
                      [this] { timeline_->isPlaying() ? timeline_->pause() : timeline_->play(); });
  scenario->addAction(tr("&Back to live"), document_, &StudioDocument::leaveScenario);
  scenario->addAction(tr("&Export played scenario as CSV…"), this,
                      [this] { exportWithDialog("scenario"); });
}

void MainWindow::buildViewMenu() {
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (const auto& [name, preset] :
       {std::pair{tr("&Perspective"), Camera::Preset::Perspective},
        std::pair{tr("&Top"), Camera::Preset::Top}, std::pair{tr("&Side"), Camera::Preset::Side},
        std::pair{tr("&Front"), Camera::Preset::Front}}) {
    viewMenu_->addAction(name, this, [this, preset, name] { showCameraPreset(preset, name); });
  }
  QAction* wrench = viewMenu_->addAction(tr("Show the arm's &wrench on the platform"));
  wrench->setCheckable(true);
  wrench->setToolTip(
      tr("Arrows at O_R: the force (blue, 1 m per 2000 N) and moment (violet, 1 m per 400 N·m) the "
         "arm exerts on the platform."));
  connect(wrench, &QAction::toggled, this, [this](bool on) {
    SceneOptions options = document_->sceneOptions();
    options.showWrench = on;
    document_->setSceneOptions(options);
  });
  explainAction_ = viewMenu_->addAction(tr("&Explain: the physics on the picture"));
  explainAction_->setCheckable(true);
  explainAction_->setObjectName("explain");
  explainAction_->setToolTip(
      tr("Each body's weight and d'Alembert force, their resultant through the COM, the critical "
         "axis and the lever arm to the resultant, the weight split by the ground; and a "
         "sentence under the view saying what uses the margin."));
  connect(explainAction_, &QAction::toggled, this, &MainWindow::setExplain);
  bannerAction_ = viewMenu_->addAction(tr("Status &banner (teaching)"));
  bannerAction_->setCheckable(true);
  bannerAction_->setObjectName("statusBanner");
  bannerAction_->setToolTip(definitionTip(Term::AvoidanceStatus));
  connect(bannerAction_, &QAction::toggled, statusBanner_, &QWidget::setVisible);
  viewMenu_->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addSeparator();
  QMenu* layouts = viewMenu_->addMenu(tr("&Layout"));
  auto* group = new QActionGroup(layouts);
  for (const QString& name : layoutNames()) {
    QAction* action =
        layouts->addAction(name == "analysis" ? tr("&Analysis: every panel")
                                              : tr("&Teaching: bigger view, larger type"));
    action->setCheckable(true);
    action->setChecked(name == layoutName_);
    action->setObjectName("layout-" + name);
    group->addAction(action);
    connect(action, &QAction::triggered, this, [this, name] { applyLayout(name); });
  }
  viewMenu_->addAction(tr("&Reset layout"), this, [this] { applyLayout(layoutName_); });
}

void MainWindow::setExplain(bool on) {
  explainAction_->setChecked(on);
  SceneOptions options = document_->sceneOptions();
  options.explain = on;
  document_->setSceneOptions(options);
}

void MainWindow::buildEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QUndoStack* stack = document_->undoStack();
  QAction* undo = stack->createUndoAction(this, tr("&Undo"));
  undo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
  QAction* redo = stack->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Reset &arm"), document_, &StudioDocument::resetArm);
  edit->addAction(tr("Reset &environment"), document_, &StudioDocument::resetEnvironment);
  connect(document_, &StudioDocument::forkedFromRun, this,
          [this](const QString& title, double seconds) {
            statusBar()->showMessage(tr("Editing live from t = %1 s of %2; Undo (Ctrl+Z) shows "
                                        "the run again.")
                                         .arg(seconds, 0, 'f', 3)
                                         .arg(title),
                                     15000);
          });
}

void MainWindow::showCameraPreset(Camera::Preset preset, QString name) {
  const Camera before = robotView_->camera();
  robotView_->showPreset(preset);
  document_->undoStack()->push(new CameraCommand(robotView_, before, robotView_->camera(),
                                                 tr("%1 view").arg(name.remove('&'))));
}

void MainWindow::updateStatus() {
  timing_->setText(tr("core: %1 µs (evaluate %2 µs, + avoidance and scene)  ·  frame %3 ms ")
                       .arg(document_->evaluationMicroseconds(), 0, 'f', 0)
                       .arg(document_->evaluateOnlyMicroseconds(), 0, 'f', 1)
                       .arg(robotView_->lastFrameMilliseconds(), 0, 'f', 1));
  timing_->setMinimumWidth(timing_->fontMetrics().horizontalAdvance(timing_->text()) + 24);
  const QStringList warnings = document_->warnings();
  warningsLabel_->setText(warnings.isEmpty()
                              ? QString()
                              : tr("%n warning(s)", nullptr, static_cast<int>(warnings.size())));
  warningsLabel_->setToolTip(warnings.join("\n"));
}

void MainWindow::updateTitle() {
  QString name = tr("no robot");
  if (document_->hasRobot()) name = QString::fromStdString(document_->model().name());
  if (!sessionPath_.isEmpty()) name += " — " + QFileInfo(sessionPath_).fileName();
  setWindowTitle(tr("%1%2 — Tipover Studio").arg(name, document_->isModified() ? " *" : ""));
}

void MainWindow::fail(const QString& title, const QString& message, bool quiet) {
  lastError_ = message;
  statusBar()->showMessage(message, 10000);
  if (quiet) return;
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

bool MainWindow::openModel(const QString& model, const QString& profile, bool quiet) {
  return openRobot({model.toStdString(), profile.toStdString(), {}, {}}, quiet);
}

bool MainWindow::openRobot(const RobotRequest& given, bool quiet) {
  RobotRequest request = given;
  for (const QString& path : QSettings().value(packagePathsKey()).toStringList())
    request.packagePaths.push_back(path.toStdString());
  const QString model = QString::fromStdString(request.model);
  LoadOptions options;
  try {
    options = loadOptionsFor(request);
  } catch (const ModelError& error) {
    fail(tr("Cannot open the robot"), QString::fromStdString(error.what()), quiet);
    return false;
  }
  std::optional<QString> problem = document_->open(options);
  if (problem && !options.basePlate && platePossible(options, document_->lastFailure())) {
    const std::optional<QString> plateProfile = chooseBasePlate(options, *problem, quiet);
    if (!plateProfile) return false;
    options.profilePath = plateProfile->toStdString();
    problem = document_->open(options);
  }
  if (problem) {
    fail(tr("Cannot open the robot"), *problem, quiet);
    return false;
  }
  sessionPath_.clear();
  lastError_.clear();
  if (QFileInfo::exists(model)) rememberRecent(QFileInfo(model).absoluteFilePath());
  const QStringList warnings = document_->warnings();
  if (!warnings.isEmpty()) statusBar()->showMessage(warnings.join("  •  "), 15000);
  updateTitle();
  return true;
}

std::optional<QString> MainWindow::chooseBasePlate(const LoadOptions& options,
                                                   const QString& loadProblem, bool quiet) {
  BasePlate plate;
  try {
    plate = suggestBasePlate(options);
  } catch (const std::exception&) {
    // The URDF fails for another reason too: the first problem is the one to fix.
    fail(tr("Cannot open the robot"), loadProblem, quiet);
    return std::nullopt;
  }
  const QString urdf = QString::fromStdString(options.urdfPath);
  const QString path = plateProfilePath(urdf);
  if (!quiet) {
    BasePlateDialog dialog(urdf, plate, path, this);
    if (dialog.exec() != QDialog::Accepted) {
      lastError_ = tr("%1: not opened: it has no wheels and no base plate was chosen").arg(urdf);
      return std::nullopt;
    }
    plate = dialog.plate();
  }
  if (const auto problem = writePlateProfile(plate, path, *fileSystemCalls_)) {
    fail(tr("Cannot save the base plate"), *problem, quiet);
    return std::nullopt;
  }
  if (quiet) {
    emit basePlateAssumed(tr("%1 has no wheels: standing it on a %2 × %3 m base plate at z = %4 m "
                             "(profile written to %5)")
                              .arg(QFileInfo(urdf).fileName())
                              .arg(plate.width, 0, 'f', 2)
                              .arg(plate.depth, 0, 'f', 2)
                              .arg(plate.height, 0, 'f', 3)
                              .arg(path));
  }
  return path;
}

bool MainWindow::openSession(const QString& path, bool quiet) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    fail(tr("Cannot open the session"), tr("%1: cannot be read: %2").arg(path, file.errorString()),
         quiet);
    return false;
  }
  try {
    Session session = sessionFromJson(file.readAll(), path);
    // A built-in model may be named instead of a path ("urdf": "paper-wmm").
    session.model.urdfPath = resolveModel(session.model.urdfPath, path.toStdString(), "model.urdf");
    const OpeningState opening{session.stateJson.toStdString(), path.toStdString() + " (state)",
                               session.avoidance.scheme, session.avoidance.period, session.margins};
    if (const auto problem = document_->open(session.model, opening)) {
      fail(tr("Cannot open the session"), *problem, quiet);
      return false;
    }
    if (session.camera) robotView_->setCamera(*session.camera);
    if (session.scenario) {
      quietRun_ = quiet;
      if (const auto problem = document_->runScenario(*session.scenario, session.scenarioTime)) {
        fail(tr("Cannot run the session's scenario"), *problem, quiet);
        return false;
      }
    }
  } catch (const std::exception& error) {
    fail(tr("Cannot open the session"), QString::fromStdString(error.what()), quiet);
    return false;
  }
  document_->setModified(false);
  sessionPath_ = path;
  rememberRecent(QFileInfo(path).absoluteFilePath());
  updateTitle();
  return true;
}

bool MainWindow::saveFile(const QString& path, const QByteArray& data) {
  // Atomic: the old file stays whole until the new one is complete.
  try {
    writeFileAtomically(path.toStdString(), data.toStdString(), *fileSystemCalls_);
  } catch (const InputError& error) {
    fail(tr("Cannot save"), QString::fromStdString(error.what()), false);
    return false;
  }
  return true;
}

bool MainWindow::saveSession(const QString& path) {
  if (!document_->hasRobot()) return false;
  Session session;
  session.model = document_->loadOptions();
  session.stateJson = stateToJson(document_->editedState());
  session.avoidance = {document_->editedParameters().scheme, document_->editedParameters().period};
  session.margins = document_->editedParameters().margins;
  session.camera = robotView_->camera();
  if (const Playback* playback = document_->playback();
      playback && !playback->source.isAutoAvoid()) {
    session.scenario = playback->source;
    session.scenarioTime = playback->time();
  }
  if (!saveFile(path, sessionToJson(session))) return false;
  sessionPath_ = path;
  document_->setModified(false);
  rememberRecent(QFileInfo(path).absoluteFilePath());
  updateTitle();
  return true;
}

bool MainWindow::runScenario(const ScenarioSource& source, bool quiet) {
  timeline_->pause();
  if (const auto problem = document_->runScenario(source)) {
    fail(tr("Cannot run the scenario"), *problem, quiet);
    return false;
  }
  lastError_.clear();
  quietRun_ = quiet;
  return true;
}

void MainWindow::onSimulationFinished() {
  const Playback* playback = document_->playback();
  statusBar()->showMessage(tr("%1: %2 samples simulated in %3 ms")
                               .arg(playback->source.title())
                               .arg(playback->samples())
                               .arg(playback->simulationMilliseconds, 0, 'f', 0),
                           10000);
  // Auto-avoid shows what the avoidance does: it plays at once.
  if (playback->source.isAutoAvoid()) timeline_->play();
  updateTitle();
}

bool MainWindow::openScenario(const QString& path, bool quiet) {
  ScenarioSource source;
  source.file = QFileInfo(path).absoluteFilePath();
  return runScenario(source, quiet);
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue("recentFiles", recent);
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent) {
    recentMenu_->addAction(path, this, [this, path] {
      if (!confirmDiscard()) return;
      if (path.endsWith(".json", Qt::CaseInsensitive))
        openSession(path);
      else
        openModel(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::confirmDiscard() {
  if (!document_->isModified()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"),
      tr("The current state has changes that are not saved in a session. Save them?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return saveCurrentSession();
  return true;
}

void MainWindow::chooseModel() {
  if (!confirmDiscard()) return;
  const QString urdf = QFileDialog::getOpenFileName(this, tr("Open a URDF"), {},
                                                    tr("URDF (*.urdf *.xml);;All files (*)"));
  if (urdf.isEmpty()) return;
  const QString stem =
      QFileInfo(urdf).path() + "/" + QFileInfo(urdf).completeBaseName() + ".profile.json";
  QString profile;
  if (!QFileInfo::exists(stem)) {
    profile = QFileDialog::getOpenFileName(this, tr("Robot profile (cancel: detect it)"),
                                           QFileInfo(urdf).path(), tr("Robot profile (*.json)"));
  }
  openModel(urdf, profile);
}

void MainWindow::chooseSession() {
  if (!confirmDiscard()) return;
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a session"), {},
                                                    tr("Tipover Studio session (*.json)"));
  if (!path.isEmpty()) openSession(path);
}

void MainWindow::chooseScenario() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a scenario"), {},
                                                    tr("Scenario (*.json);;All files (*)"));
  if (!path.isEmpty()) openScenario(path);
}

bool MainWindow::saveSessionAs() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save the session"), sessionPath_,
                                              tr("Tipover Studio session (*.json)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(".json", Qt::CaseInsensitive)) path += ".json";
  return saveSession(path);
}

bool MainWindow::saveCurrentSession() {
  return sessionPath_.isEmpty() ? saveSessionAs() : saveSession(sessionPath_);
}

void MainWindow::editPackagePaths() {
  QSettings settings;
  bool ok = false;
  const QString text = QInputDialog::getMultiLineText(
      this, tr("Package search paths"),
      tr("Folders searched for package://PKG/… (PKG/ under each), one per line; used when a URDF "
         "is opened:"),
      settings.value(packagePathsKey()).toStringList().join("\n"), &ok);
  if (!ok) return;
  QStringList paths;
  for (const QString& line : text.split('\n')) {
    if (!line.trimmed().isEmpty()) paths << line.trimmed();
  }
  settings.setValue(packagePathsKey(), paths);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(kLayoutVersion));
  event->accept();
}

}  // namespace tipover::studio
