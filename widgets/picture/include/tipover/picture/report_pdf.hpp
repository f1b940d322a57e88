// The one-click report as a PDF (`tipover report`, the studio's File → Report…): a first page
// of vector drawings (a perspective view of the robot over its support polygon, the polygon
// from above with the COM and ZMP, the TOM bars, the TOM and √σ history of a run), then the
// report's tables (tipover/app/report_content.hpp). Drawn with QPdfWriter and QTextDocument
// (Qt Gui only, offscreen: no display, no OpenGL); no Qt type in this header.
#pragma once

#include <string>

#include "tipover/app/report_content.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

enum class ReportPage { A4, Letter };

struct ReportInput {
  const LoadedRobot& robot;
  const Parameters& parameters;
  const State& state;
  const Workspace& workspace;  // evaluate() and computeBodyPoses() done for `state`
  const ReportContent& content;
  const SimulationHistory* history = nullptr;  // a run's history, or none for one state
  double markTime = 0.0;                       // the reported instant within the history, s
  ReportPage page = ReportPage::A4;
};

// The PDF's bytes. Creates an offscreen QGuiApplication when there is none; throws
// std::runtime_error when Qt cannot write it.
[[nodiscard]] std::string reportPdf(const ReportInput& input);

}  // namespace tipover
