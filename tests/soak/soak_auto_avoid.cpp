// The soak of the GUI's auto-avoid (scripts/soak, not in CI): Tipover Studio's window on the
// paper robot, its Auto-avoid button pressed for RUNS runs of 60 s of simulated time each (the
// panel's longest), each run replacing the last as in the GUI. Prints the resident size after
// the first run and after the last, and every Qt warning; exits 1 on a warning or a failed run.
#include <QApplication>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTest>
#include <cstdio>
#include <fstream>
#include <string>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/timeline.hpp"

namespace {

int warnings = 0;

void countWarnings(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type == QtDebugMsg || type == QtInfoMsg) return;
  ++warnings;
  std::fprintf(stderr, "warning: %s\n", qPrintable(message));
}

long residentKilobytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// One press of Auto-avoid for 60 s; true when the run ended without a problem.
bool autoAvoidOnce(tipover::studio::MainWindow& window) {
  window.timeline()->pause();  // the last run's playback: the button would stop it
  window.avoidancePanel()->autoAvoidDuration()->setValue(60.0);
  window.avoidancePanel()->autoAvoidButton()->click();
  const bool ended =
      QTest::qWaitFor([&] { return !window.document()->isSimulating(); }, 10 * 60 * 1000);
  return ended && window.lastError().isEmpty() && window.document()->playback() != nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each run's line as it ends, through a pipe too
  qInstallMessageHandler(countWarnings);
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  const int runs = argc > 1 ? std::stoi(argv[1]) : 10;
  tipover::studio::MainWindow window;
  window.show();
  if (!window.openModel("paper-wmm", {}, true)) {
    std::fprintf(stderr, "cannot open paper-wmm: %s\n", qPrintable(window.lastError()));
    return 1;
  }
  long first = 0;
  for (int run = 1; run <= runs; ++run) {
    if (!autoAvoidOnce(window)) {
      std::fprintf(stderr, "run %d failed: %s\n", run, qPrintable(window.lastError()));
      return 1;
    }
    if (run == 1) first = residentKilobytes();
    std::printf("auto-avoid run %d (60 s simulated): resident %ld kB\n", run, residentKilobytes());
  }
  const long last = residentKilobytes();
  std::printf(
      "auto-avoid: %d s simulated, resident %ld kB after the first run, %ld kB after the "
      "last (%+ld kB), %d warnings\n",
      60 * runs, first, last, last - first, warnings);
  return warnings == 0 ? 0 : 1;
}
