// tipover-studio [--model M] [--profile P] [--package-path DIR]... [--base-plate[=WxD]]
//                [--session S] [--screenshot FILE] [--show-dock NAME]... [--hide-dock NAME]...
//                [--map]
//                [--workspace-map Z,KG]
// Opens the main window on a model (the model options as `tipover` takes them,
// tipover/app/robot.hpp; paper-wmm by default) or a session. With --screenshot it renders
// the window once, writes it as PNG and exits; a URDF without wheels or profile then stands
// on the suggested base plate without asking (one line on stderr says so). --show-dock raises
// a dock (its object name: margins, map, polygon, ...) and --hide-dock hides one, --map computes
// the Map panel's map and --workspace-map the workspace map on the ground (tool height z in m,
// payload in kg), each before the screenshot is taken.
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/map_panel.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/teaching.hpp"

namespace {

// --base-plate=WxD is split off before the parser, which knows only the flag.
std::optional<QString> takeBasePlateSize(QStringList& arguments) {
  for (QString& argument : arguments) {
    if (!argument.startsWith("--base-plate=")) continue;
    const QString sizes = argument.mid(QString("--base-plate=").size());
    argument = "--base-plate";
    return sizes;
  }
  return std::nullopt;
}

// The model options, with the meaning and help text `tipover` gives them.
void addRobotOptions(QCommandLineParser& parser) {
  for (const tipover::RobotOption& option : tipover::robotOptions()) {
    parser.addOption(QCommandLineOption(option.name, option.help, option.valueName));
  }
}

// The robot the model options ask for (paper-wmm by default). Throws std::invalid_argument
// for a base plate size that is not WxD.
tipover::RobotRequest robotRequest(const QCommandLineParser& parser,
                                   const std::optional<QString>& plateSize) {
  tipover::RobotRequest request{
      parser.isSet("model") ? parser.value("model").toStdString() : "paper-wmm",
      parser.value("profile").toStdString(),
      {},
      {}};
  for (const QString& path : parser.values("package-path"))
    request.packagePaths.push_back(path.toStdString());
  if (parser.isSet("base-plate")) {
    request.basePlate = plateSize ? tipover::parseBasePlateSize(plateSize->toStdString())
                                  : tipover::BasePlateRequest{};
  }
  return request;
}

// OpenGL 2.1 compatibility: what the renderer's GLSL 1.20 needs, and what Mesa's llvmpipe
// gives everywhere. Set before the application exists (style.md §12).
void useOpenGl21() {
  QSurfaceFormat format;
  format.setVersion(2, 1);
  format.setProfile(QSurfaceFormat::CompatibilityProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  QSurfaceFormat::setDefaultFormat(format);
}

// The options that arrange the window before a screenshot.
struct ViewOptions {
  QCommandLineOption showDock{"show-dock", "Raise the dock NAME (margins, map, ...).", "NAME"};
  QCommandLineOption hideDock{"hide-dock", "Hide the dock NAME.", "NAME"};
  QCommandLineOption map{"map", "Compute the Map panel's map (payload × slope)."};
  QCommandLineOption workspaceMap{
      "workspace-map", "Compute the workspace map at tool height Z (m) with KG of payload.",
      "Z,KG"};
  QCommandLineOption banner{"status-banner", "Show the status banner over the 3D view."};
};

// Raises and hides the docks and starts the maps the options ask for: 0, or 2 after one line
// on stderr for a bad value.
int arrangeView(const QCommandLineParser& parser, const ViewOptions& o,
                tipover::studio::MainWindow& window, bool opened) {
  for (const QCommandLineOption* option : {&o.showDock, &o.hideDock}) {
    for (const QString& name : parser.values(*option)) {
      auto* dock = window.findChild<QDockWidget*>(name);
      if (dock == nullptr) {
        std::fprintf(stderr, "tipover-studio: --%s: no dock '%s'\n",
                     qPrintable(option->names().front()), qPrintable(name));
        return 2;
      }
      option == &o.showDock ? dock->raise() : dock->hide();
    }
  }
  if (parser.isSet(o.banner)) window.statusBanner()->show();
  auto* mapPanel = window.findChild<tipover::studio::MapPanel*>();
  if (opened && parser.isSet(o.map)) mapPanel->compute();
  if (opened && parser.isSet(o.workspaceMap)) {
    const QStringList numbers = parser.value(o.workspaceMap).split(',');
    bool zOk = false, kgOk = false;
    const double z = numbers.value(0).toDouble(&zOk), kg = numbers.value(1).toDouble(&kgOk);
    if (numbers.size() != 2 || !zOk || !kgOk) {
      std::fprintf(stderr, "tipover-studio: --workspace-map: expected Z,KG, got '%s'\n",
                   qPrintable(parser.value(o.workspaceMap)));
      return 2;
    }
    mapPanel->computeWorkspaceMap(z, kg, 80);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  useOpenGl21();

  // Our arguments are read before QApplication takes its own: on X11 it would swallow
  // "--session" as the session manager's option.
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);

  QApplication app(argc, argv);
  QApplication::setApplicationName("Tipover Studio");
  QApplication::setOrganizationName("tipover");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("Live tip-over stability of a wheeled mobile manipulator.");
  parser.addHelpOption();
  parser.addVersionOption();
  addRobotOptions(parser);
  const QCommandLineOption session("session", "Session file to open (model, state, view).", "S");
  const QCommandLineOption screenshot("screenshot",
                                      "Render the window once, write it as PNG and exit.", "FILE");
  const ViewOptions view;
  parser.addOptions({session, screenshot, view.showDock, view.hideDock, view.map, view.workspaceMap,
                     view.banner});
  const std::optional<QString> plateSize = takeBasePlateSize(arguments);
  parser.process(arguments);

  tipover::RobotRequest request;
  try {
    request = robotRequest(parser, plateSize);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "tipover-studio: --base-plate: %s\n", error.what());
    return 2;
  }

  tipover::studio::MainWindow window;
  QObject::connect(&window, &tipover::studio::MainWindow::basePlateAssumed, &window,
                   [](const QString& sentence) {
                     std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(sentence));
                   });
  const bool quiet = parser.isSet(screenshot);
  const bool ok = parser.isSet(session) ? window.openSession(parser.value(session), quiet)
                                        : window.openRobot(request, quiet);
  window.show();
  if (const int bad = arrangeView(parser, view, window, ok); bad != 0) return bad;
  auto* mapPanel = window.findChild<tipover::studio::MapPanel*>();

  // Alive until exec() returns: the timer's copy of `shoot` calls it again while work goes on.
  int status = 0;
  std::function<void()> shoot;
  if (parser.isSet(screenshot)) {
    if (!ok) {
      std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(window.lastError()));
      return 1;
    }
    // Let the window lay out, a session's scenario finish simulating, the 3D view draw and the
    // charts redraw once, then write it.
    shoot = [&] {
      if (window.document()->isSimulating() || mapPanel->isComputing() ||
          mapPanel->isComputingWorkspace()) {
        QTimer::singleShot(100, &window, shoot);
        return;
      }
      if (!window.lastError().isEmpty()) {
        std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(window.lastError()));
        QApplication::exit(1);
        return;
      }
      if (!window.saveScreenshot(parser.value(screenshot))) {
        std::fprintf(stderr, "tipover-studio: cannot write %s\n",
                     qPrintable(parser.value(screenshot)));
        status = 1;
      }
      QApplication::exit(status);
    };
    QTimer::singleShot(700, &window, shoot);
  }
  return QApplication::exec();
}
