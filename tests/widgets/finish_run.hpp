// Waiting in a Qt test for the run the window started on the document's worker thread.
#pragma once

#include <QTest>

#include "tipover/widgets/main_window.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

// Processes events until the run ends (at most four minutes: a sanitized build under load is slow);
// true when it ended and showed without a problem.
inline bool finishRun(MainWindow& window) {
  const bool ended = QTest::qWaitFor([&] { return !window.document()->isSimulating(); }, 240000);
  return ended && window.lastError().isEmpty() && window.document()->playback() != nullptr;
}

}  // namespace tipover::studio
