// tipover-studio [--model M] [--profile P] [--package-path DIR]... [--base-plate[=WxD]]
//                [--session S] [--screenshot FILE] [--show-dock NAME]... [--hide-dock NAME]...
//                [--map] [--workspace-map Z,KG] [--layout analysis|teaching] [--size WxH]
//                [--status-banner] [--explain] [--print-startup-time]
// Opens the main window on a model (the model options as `tipover` takes them,
// tipover/app/robot.hpp; paper-wmm by default) or a session. With --screenshot it renders
// the window once, writes it as PNG and exits; a URDF without wheels or profile then stands
// on the suggested base plate without asking (one line on stderr says so). --show-dock raises
// a dock (its object name: margins, map, polygon, ...) and --hide-dock hides one, --map computes
// the Map panel's map and --workspace-map the workspace map on the ground (tool height z in m,
// payload in kg), each before the screenshot is taken. --layout arranges the docks as the View
// menu's layout of that name, --size gives the window's size (1280x720), --explain turns the
// Explain overlay on (View → Explain), and --print-startup-time prints the time from the process's
// start to the 3D view's first frame and exits.
#include <unistd.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/map_panel.hpp"
#include "tipover/widgets/robot_view.hpp"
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
  QCommandLineOption layout{"layout", "Arrange the docks as the layout NAME (analysis, teaching).",
                            "NAME"};
  QCommandLineOption size{"size", "The window's size in pixels, WxH (1280x720).", "WxH"};
  QCommandLineOption workspaceMap{
      "workspace-map", "Compute the workspace map at tool height Z (m) with KG of payload.",
      "Z,KG"};
  QCommandLineOption banner{"status-banner", "Show the status banner over the 3D view."};
  QCommandLineOption teachingPreset{
      "teaching-preset",
      "Play the teaching preset with and without avoidance and show its instant T (s).", "T"};
  QCommandLineOption explain{
      "explain", "Draw the physics on the 3D view, with its sentence (View → Explain)."};
};

// Raises and hides the docks and starts the maps the options ask for: 0, or 2 after one line
// on stderr for a bad value.
int arrangeView(const QCommandLineParser& parser, const ViewOptions& o,
                tipover::studio::MainWindow& window, bool opened) {
  if (parser.isSet(o.layout) && !window.applyLayout(parser.value(o.layout))) {
    std::fprintf(stderr, "tipover-studio: --layout: no layout '%s' (analysis, teaching)\n",
                 qPrintable(parser.value(o.layout)));
    return 2;
  }
  if (parser.isSet(o.size)) {
    const QStringList sides = parser.value(o.size).split('x');
    const int width = sides.value(0).toInt(), height = sides.value(1).toInt();
    if (sides.size() != 2 || width <= 0 || height <= 0) {
      std::fprintf(stderr, "tipover-studio: --size: expected WxH, got '%s'\n",
                   qPrintable(parser.value(o.size)));
      return 2;
    }
    window.resize(width, height);
  }
  for (const QCommandLineOption* option : {&o.showDock, &o.hideDock}) {
    for (const QString& name : parser.values(*option)) {
      auto* dock = window.findChild<QDockWidget*>(name);
      if (dock == nullptr) {
        std::fprintf(stderr, "tipover-studio: --%s: no dock '%s'\n",
                     qPrintable(option->names().front()), qPrintable(name));
        return 2;
      }
      if (option == &o.showDock) {
        dock->show();
        dock->raise();
      } else {
        dock->hide();
      }
    }
  }
  if (parser.isSet(o.banner)) window.statusBanner()->show();
  if (opened && parser.isSet(o.teachingPreset)) {
    bool ok = false;
    const double time = parser.value(o.teachingPreset).toDouble(&ok);
    if (!ok) {
      std::fprintf(stderr, "tipover-studio: --teaching-preset: expected a time in s, got '%s'\n",
                   qPrintable(parser.value(o.teachingPreset)));
      return 2;
    }
    auto* document = window.document();
    QObject::connect(document, &tipover::studio::StudioDocument::simulationFinished, &window,
                     [document, time] { document->showScenarioTime(time); });
    if (!window.playTeachingPreset(true)) {
      std::fprintf(stderr, "tipover-studio: --teaching-preset: %s\n",
                   qPrintable(window.lastError()));
      return 2;
    }
  }
  if (parser.isSet(o.explain)) window.setExplain(true);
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

// Milliseconds since this process started (its start time in /proc/self/stat, in clock ticks
// since boot, against CLOCK_BOOTTIME), or a negative number where that cannot be read.
double millisecondsSinceProcessStart() {
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t afterName = text.rfind(')');
  if (afterName == std::string::npos) return -1.0;
  std::istringstream fields(text.substr(afterName + 2));
  std::string field;
  for (int k = 3; k < 22 && fields >> field; ++k) {
  }
  unsigned long long startTicks = 0;
  timespec now{};
  if (!(fields >> startTicks) || clock_gettime(CLOCK_BOOTTIME, &now) != 0) return -1.0;
  const double start = static_cast<double>(startTicks) / static_cast<double>(sysconf(_SC_CLK_TCK));
  return 1e3 * (static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec) - start);
}

// Prints the time from the process's start to the 3D view's first frame, then quits.
void printStartupTimeOnFirstFrame(tipover::studio::MainWindow& window) {
  QObject::connect(
      window.robotView(), &tipover::studio::RobotView::frameRendered, &window,
      [] {
        std::printf("tipover-studio: first frame %.0f ms after the process started\n",
                    millisecondsSinceProcessStart());
        std::fflush(stdout);
        // The first frame may come before exec() runs: quit from the event loop.
        QTimer::singleShot(0, [] { QApplication::exit(0); });
      },
      Qt::SingleShotConnection);
}

// Writes the window to `path` as PNG once it has laid out, a session's scenario has finished
// simulating, the maps are computed and the 3D view and the charts have drawn, then quits:
// 0, or 1 with the problem on standard error.
void screenshotWhenReady(tipover::studio::MainWindow& window, const QString& path) {
  auto* mapPanel = window.findChild<tipover::studio::MapPanel*>();
  auto* poll = new QTimer(&window);
  poll->setInterval(100);
  QObject::connect(poll, &QTimer::timeout, &window, [&window, mapPanel, poll, path] {
    if (window.document()->isSimulating() || mapPanel->isComputing() ||
        mapPanel->isComputingWorkspace())
      return;
    poll->stop();
    QString problem = window.lastError();
    if (problem.isEmpty() && !window.saveScreenshot(path)) problem = "cannot write " + path;
    if (!problem.isEmpty()) std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(problem));
    QApplication::exit(problem.isEmpty() ? 0 : 1);
  });
  QTimer::singleShot(700, poll, qOverload<>(&QTimer::start));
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
  const QCommandLineOption startupTime(
      "print-startup-time", "Print the time from process start to the first 3D frame and exit.");
  parser.addOptions({session, screenshot, startupTime, view.showDock, view.hideDock, view.map,
                     view.workspaceMap, view.layout, view.size, view.banner, view.explain,
                     view.teachingPreset});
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
  if (parser.isSet(startupTime)) printStartupTimeOnFirstFrame(window);
  const bool quiet = parser.isSet(screenshot) || parser.isSet(startupTime);
  const bool ok = parser.isSet(session) ? window.openSession(parser.value(session), quiet)
                                        : window.openRobot(request, quiet);
  window.show();
  if (const int bad = arrangeView(parser, view, window, ok); bad != 0) return bad;
  if (parser.isSet(screenshot)) {
    if (!ok) {
      std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(window.lastError()));
      return 1;
    }
    screenshotWhenReady(window, parser.value(screenshot));
  }
  return QApplication::exec();
}
