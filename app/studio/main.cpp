// tipover-studio [--model M] [--profile P] [--session S] [--screenshot FILE]
// Opens the main window on a model (a URDF or a built-in name; paper-wmm by default) or a
// session. With --screenshot it renders the window once, writes it as PNG and exits; a URDF
// without wheels or profile then stands on the suggested base plate without asking (one line
// on stderr says so).
#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/studio_document.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <functional>

int main(int argc, char** argv) {
  // OpenGL 2.1 compatibility: what the renderer's GLSL 1.20 needs, and what Mesa's llvmpipe
  // gives everywhere. Set before the application exists (style.md §12).
  QSurfaceFormat format;
  format.setVersion(2, 1);
  format.setProfile(QSurfaceFormat::CompatibilityProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  QSurfaceFormat::setDefaultFormat(format);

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
  const QCommandLineOption model("model", "URDF path or built-in model name (default paper-wmm).", "M");
  const QCommandLineOption profile("profile", "Robot profile for the URDF (default: beside it, or detected).", "P");
  const QCommandLineOption session("session", "Session file to open (model, state, view).", "S");
  const QCommandLineOption screenshot("screenshot", "Render the window once, write it as PNG and exit.", "FILE");
  parser.addOptions({model, profile, session, screenshot});
  parser.process(arguments);

  tipover::studio::MainWindow window;
  QObject::connect(&window, &tipover::studio::MainWindow::basePlateAssumed, &window,
                   [](const QString& sentence) { std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(sentence)); });
  const bool quiet = parser.isSet(screenshot);
  bool ok = true;
  if (parser.isSet(session)) {
    ok = window.openSession(parser.value(session), quiet);
  } else {
    ok = window.openModel(parser.isSet(model) ? parser.value(model) : QStringLiteral("paper-wmm"), parser.value(profile), quiet);
  }
  window.show();

  if (parser.isSet(screenshot)) {
    if (!ok) {
      std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(window.lastError()));
      return 1;
    }
    // Let the window lay out, a session's scenario finish simulating, the 3D view draw and the
    // charts redraw once, then write it.
    int status = 0;
    std::function<void()> shoot = [&] {
      if (window.document()->isSimulating()) {
        QTimer::singleShot(100, &window, shoot);
        return;
      }
      if (!window.lastError().isEmpty()) {
        std::fprintf(stderr, "tipover-studio: %s\n", qPrintable(window.lastError()));
        QApplication::exit(1);
        return;
      }
      if (!window.saveScreenshot(parser.value(screenshot))) {
        std::fprintf(stderr, "tipover-studio: cannot write %s\n", qPrintable(parser.value(screenshot)));
        status = 1;
      }
      QApplication::exit(status);
    };
    QTimer::singleShot(700, &window, shoot);
  }
  return QApplication::exec();
}
