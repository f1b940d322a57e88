// The report's charts, as vectors: the TOM bars and the history of a run.
#include <QPainterPath>
#include <algorithm>
#include <array>
#include <cmath>

#include "heat_map_internal.hpp"
#include "report_internal.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/scene/scene.hpp"

namespace tipover::picture {
namespace {

// The TOM_2, TOM_1 and 0 levels with their names.
struct Level {
  double value;
  const char* name;
  Qt::PenStyle style;
};

std::array<Level, 3> levelsOf(const Parameters& parameters) {
  return {Level{parameters.margins.tom2, "TOM_2", Qt::DashLine},
          Level{parameters.margins.tom1, "TOM_1", Qt::DashDotLine}, Level{0.0, "0", Qt::SolidLine}};
}

void drawTitle(QPainter& painter, const QRectF& box, const QString& title) {
  painter.setPen(Qt::black);
  painter.setFont(QFont("DejaVu Sans", 7, QFont::Bold));
  painter.drawText(box.adjusted(4, 2, -4, 0), Qt::AlignTop | Qt::AlignLeft, title);
  painter.setFont(QFont("DejaVu Sans", 6));
}

// Ticks along the frame's y axis (values) with their grid lines.
void drawValueTicks(QPainter& painter, const Frame& frame) {
  for (double tick : niceTicks(frame.y0, frame.y1, 5)) {
    const QPointF at = frame.at(frame.x0, tick);
    painter.setPen(QPen(QColor(225, 225, 225), 0.4));
    painter.drawLine(at, QPointF(frame.plot.right(), at.y()));
    painter.setPen(Qt::black);
    painter.drawText(QRectF(at.x() - 44, at.y() - 6, 40, 12), Qt::AlignRight | Qt::AlignVCenter,
                     QString::number(tick, 'g', 6));
  }
}

void drawTimeTicks(QPainter& painter, const Frame& frame) {
  for (double tick : niceTicks(frame.x0, frame.x1, 6)) {
    const QPointF at = frame.at(tick, frame.y0);
    painter.setPen(QPen(Qt::black, 0.4));
    painter.drawLine(at, at + QPointF(0, 2));
    painter.drawText(QRectF(at.x() - 20, at.y() + 2, 40, 10), Qt::AlignHCenter | Qt::AlignTop,
                     QString::number(tick, 'g', 6));
  }
  painter.drawText(QRectF(frame.plot.right() - 40, frame.plot.bottom() + 10, 40, 10),
                   Qt::AlignRight, "t (s)");
}

// The samples drawn: at most about 600 per curve.
int strideOf(int samples) { return std::max(1, samples / 600); }

void drawCurve(QPainter& painter, const Frame& frame, const std::vector<double>& time,
               const auto& valueAt, const QPen& pen) {
  QPainterPath path;
  const int n = static_cast<int>(time.size());
  const int stride = strideOf(n);
  for (int k = 0; k < n; k += stride) {
    const QPointF p = frame.at(time[static_cast<std::size_t>(k)], valueAt(k));
    if (k == 0)
      path.moveTo(p);
    else
      path.lineTo(p);
  }
  const QPointF last = frame.at(time.back(), valueAt(n - 1));
  path.lineTo(last);
  painter.setPen(pen);
  painter.setBrush(Qt::NoBrush);
  painter.drawPath(path);
}

void drawMarkTime(QPainter& painter, const Frame& frame, double t) {
  painter.setPen(QPen(QColor(90, 90, 90), 0.6, Qt::DotLine));
  painter.drawLine(frame.at(t, frame.y0), frame.at(t, frame.y1));
}

void drawTomHistory(QPainter& painter, const QRectF& box, const ReportInput& input) {
  const SimulationHistory& h = *input.history;
  drawTitle(painter, box, "TOM of each axis against time (N·m)");
  double low = std::min(h.tom.minCoeff(), input.parameters.margins.tom2);
  double high = std::max(h.tom.maxCoeff(), 0.0);
  const double pad = 0.08 * (high - low) + 1e-9;
  const Frame frame{box.adjusted(50, 16, -8, -22), h.time.front(),
                    std::max(h.time.back(), h.time.front() + 1e-9), low - pad, high + pad};
  drawValueTicks(painter, frame);
  drawTimeTicks(painter, frame);
  for (const Level& level : levelsOf(input.parameters)) {
    painter.setPen(QPen(QColor(120, 120, 120), 0.6, level.style));
    const QPointF a = frame.at(frame.x0, level.value);
    painter.drawLine(a, frame.at(frame.x1, level.value));
    const bool below = level.value == input.parameters.margins.tom1;  // close to 0
    painter.drawText(a + QPointF(2, below ? 8 : -2), level.name);
  }
  for (int axis = 0; axis < static_cast<int>(h.tom.rows()); ++axis) {
    drawCurve(
        painter, frame, h.time, [&](int k) { return h.tom(axis, k); }, QPen(axisColour(axis), 0.9));
    painter.setPen(axisColour(axis));
    painter.drawText(
        QPointF(frame.plot.right() - 150 + 38 * (axis % 4), frame.plot.top() + 8 + 8 * (axis / 4)),
        QString::fromStdString(input.robot.model.axisName(axis)));
  }
  drawMarkTime(painter, frame, input.markTime);
}

void drawSigmaHistory(QPainter& painter, const QRectF& box, const ReportInput& input) {
  const SimulationHistory& h = *input.history;
  drawTitle(painter, box, "√σ against time (N·m, Eq. 35)");
  const double high = *std::max_element(h.sqrtSigma.begin(), h.sqrtSigma.end());
  const Frame frame{box.adjusted(50, 16, -8, -22), h.time.front(),
                    std::max(h.time.back(), h.time.front() + 1e-9), 0.0, high * 1.1 + 1e-9};
  drawValueTicks(painter, frame);
  drawTimeTicks(painter, frame);
  drawCurve(
      painter, frame, h.time, [&](int k) { return h.sqrtSigma[static_cast<std::size_t>(k)]; },
      QPen(QColor(40, 40, 160), 0.9));
  drawMarkTime(painter, frame, input.markTime);
}

}  // namespace

QColor axisColour(int k) {
  static const QColor kColours[] = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127)};
  return kColours[k % 8];
}

void drawTomBars(QPainter& painter, const QRectF& box, const ReportInput& input) {
  const Model& model = input.robot.model;
  const Report& report = input.workspace.report;
  drawTitle(painter, box,
            "Tip-over moment per axis (N·m): tipping at 0, stop at TOM_1, "
            "avoidance from TOM_2");
  double low = input.parameters.margins.tom2, high = 0.0;
  for (double tom : report.tom) low = std::min(low, tom), high = std::max(high, tom);
  const double pad = 0.08 * (high - low) + 1e-9;
  const int n = model.axisCount();
  const Frame frame{box.adjusted(50, 16, -60, -14), low - pad, high + pad, 0.0,
                    static_cast<double>(n)};
  for (double tick : niceTicks(frame.x0, frame.x1, 6)) {
    const QPointF at = frame.at(tick, 0.0);
    painter.setPen(QPen(QColor(225, 225, 225), 0.4));
    painter.drawLine(at, frame.at(tick, n));
    painter.setPen(Qt::black);
    painter.drawText(QRectF(at.x() - 20, at.y() + 1, 40, 10), Qt::AlignHCenter | Qt::AlignTop,
                     QString::number(tick, 'g', 6));
  }
  for (int i = 0; i < n; ++i) {
    const double tom = report.tom[static_cast<std::size_t>(i)];
    const double row = n - 1 - i;
    const QRectF bar =
        QRectF(frame.at(std::min(0.0, tom), row + 0.8), frame.at(std::max(0.0, tom), row + 0.2));
    const MarginBand band = marginBand(tom, input.parameters.margins);
    const studio::Color c = studio::axisColor(band);
    painter.setPen(QPen(Qt::black, 0.3));
    painter.setBrush(QColor::fromRgbF(c[0], c[1], c[2]));
    painter.drawRect(bar);
    painter.drawText(QRectF(box.left(), bar.top(), 46, bar.height()),
                     Qt::AlignRight | Qt::AlignVCenter, QString::fromStdString(model.axisName(i)));
    painter.drawText(QRectF(frame.plot.right() + 4, bar.top(), 56, bar.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(reportNumber(tom)));
  }
  // TOM_1 is written left of its line, the others right of theirs: TOM_1 and 0 are close.
  for (const Level& level : levelsOf(input.parameters)) {
    painter.setPen(QPen(QColor(60, 60, 60), 0.7, level.style));
    const QPointF top = frame.at(level.value, n);
    painter.drawLine(frame.at(level.value, 0.0), top);
    const bool left = level.value == input.parameters.margins.tom1;
    painter.drawText(QRectF(top.x() + (left ? -42 : 2), top.y() - 2, 40, 9),
                     (left ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter, level.name);
  }
}

void drawHistory(QPainter& painter, const QRectF& box, const ReportInput& input) {
  if (input.history == nullptr || input.history->samples() < 2) {
    drawTitle(painter, box, "History");
    painter.drawText(box.adjusted(4, 16, -4, 0), Qt::AlignTop | Qt::AlignLeft,
                     "One state: no history (run 'tipover report --scenario FILE' for a run's "
                     "TOM and √σ against time).");
    return;
  }
  const QRectF left(box.left(), box.top(), box.width() * 0.6, box.height());
  const QRectF right(left.right(), box.top(), box.width() - left.width(), box.height());
  drawTomHistory(painter, left, input);
  drawSigmaHistory(painter, right, input);
}

}  // namespace tipover::picture
