#include "tipover/picture/heat_map.hpp"

#include <QBuffer>
#include <QFont>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>
#include <cmath>
#include <stdexcept>

#include "heat_map_internal.hpp"

namespace tipover {
namespace {

using picture::Frame;
using picture::Range;

constexpr int kWidth = kHeatMapWidth, kHeight = kHeatMapHeight;

void quiet(QtMsgType, const QMessageLogContext&, const QString&) {}

QString text(const std::string& s) { return QString::fromStdString(s); }

QString tickText(double value) { return QString::number(value, 'g', 6); }

// The pen of the k-th level: dashed, solid, then bold.
QPen levelPen(std::size_t k, const QColor& colour) {
  QPen pen(colour, k == 2 ? 3.0 : 2.0);
  if (k == 0) pen.setStyle(Qt::DashLine);
  pen.setCosmetic(true);
  return pen;
}

void drawAxes(QPainter& p, const Frame& f, const HeatMap& map) {
  p.setPen(QPen(Qt::black, 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(f.plot);
  const QFontMetricsF metrics(p.font());
  for (const double t : picture::niceTicks(f.x0, f.x1, 8)) {
    const QPointF at = f.at(t, f.y0);
    p.drawLine(at, at + QPointF(0, 6));
    const QString label = tickText(t);
    p.drawText(
        QPointF(at.x() - metrics.horizontalAdvance(label) / 2, at.y() + 8 + metrics.ascent()),
        label);
  }
  const QPointF xLabelAt(f.plot.center().x() - metrics.horizontalAdvance(text(map.xLabel)) / 2,
                         f.plot.bottom() + 30 + metrics.ascent());
  p.drawText(xLabelAt, text(map.xLabel));
  for (const double t : picture::niceTicks(f.y0, f.y1, 8)) {
    const QPointF at = f.at(f.x0, t);
    p.drawLine(at, at - QPointF(6, 0));
    const QString label = tickText(t);
    p.drawText(
        QPointF(at.x() - 10 - metrics.horizontalAdvance(label), at.y() + metrics.ascent() / 2 - 1),
        label);
  }
  p.save();
  const QString yLabel = text(map.y.empty() ? map.valueLabel : map.yLabel);
  p.translate(f.plot.left() - 70, f.plot.center().y() + metrics.horizontalAdvance(yLabel) / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), yLabel);
  p.restore();
}

void drawCells(QPainter& p, const Frame& f, const HeatMap& map, const Range& range) {
  const std::size_t nx = map.x.size();
  p.setRenderHint(QPainter::Antialiasing, false);  // no seams between the cells
  for (std::size_t j = 0; j < map.y.size(); ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const double v = map.values[i + nx * j];
      const QPointF a = f.at(picture::edge(map.x, i), picture::edge(map.y, j + 1));
      const QPointF b = f.at(picture::edge(map.x, i + 1), picture::edge(map.y, j));
      p.fillRect(QRectF(a, b),
                 std::isfinite(v) ? picture::colourAt(range.fraction(v)) : QColor(200, 200, 200));
    }
  }
  p.setRenderHint(QPainter::Antialiasing, true);
  for (std::size_t k = 0; k < map.levels.size(); ++k) {
    p.setPen(levelPen(k, k == 0 ? QColor(255, 255, 255) : QColor(0, 0, 0)));
    for (const QLineF& segment : picture::contourSegments(map, map.levels[k].value))
      p.drawLine(f.at(segment.x1(), segment.y1()), f.at(segment.x2(), segment.y2()));
  }
}

void drawColourBar(QPainter& p, const QRectF& bar, const HeatMap& map, const Range& range) {
  constexpr int kSteps = 200;
  for (int s = 0; s < kSteps; ++s) {
    const double top = bar.top() + bar.height() * s / kSteps;
    p.fillRect(QRectF(bar.left(), top, bar.width(), bar.height() / kSteps + 0.5),
               picture::colourAt(1.0 - (s + 0.5) / kSteps));
  }
  p.setPen(QPen(Qt::black, 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  const QFontMetricsF metrics(p.font());
  const auto yOf = [&](double v) { return bar.bottom() - range.fraction(v) * bar.height(); };
  for (const double t : picture::niceTicks(range.low, range.high, 8)) {
    const double y = yOf(t);
    p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 5, y));
    p.drawText(QPointF(bar.right() + 8, y + metrics.ascent() / 2 - 1), tickText(t));
  }
  for (std::size_t k = 0; k < map.levels.size(); ++k) {
    const double v = map.levels[k].value;
    if (v < range.low || v > range.high) continue;
    p.setPen(levelPen(k, k == 0 ? QColor(255, 255, 255) : QColor(0, 0, 0)));
    p.drawLine(QPointF(bar.left(), yOf(v)), QPointF(bar.right(), yOf(v)));
  }
  p.setPen(Qt::black);
  p.drawText(QPointF(bar.left() - 10, bar.top() - 12), text(map.valueLabel));
}

void drawCurve(QPainter& p, const Frame& f, const HeatMap& map) {
  for (std::size_t k = 0; k < map.levels.size(); ++k) {
    const double v = map.levels[k].value;
    if (v < f.y0 || v > f.y1) continue;
    p.setPen(levelPen(k, QColor(120, 120, 120)));
    p.drawLine(f.at(f.x0, v), f.at(f.x1, v));
  }
  p.setPen(QPen(QColor(165, 0, 38), 2.0));
  QPainterPath path;
  bool drawing = false;
  for (std::size_t i = 0; i < map.x.size(); ++i) {
    const double v = map.values[i];
    if (!std::isfinite(v)) {
      drawing = false;
      continue;
    }
    if (drawing)
      path.lineTo(f.at(map.x[i], v));
    else
      path.moveTo(f.at(map.x[i], v));
    drawing = true;
  }
  p.drawPath(path);
}

void drawLegend(QPainter& p, const HeatMap& map, double left, double top, bool curve) {
  const QFontMetricsF metrics(p.font());
  double x = left;
  for (std::size_t k = 0; k < map.levels.size(); ++k) {
    p.setPen(levelPen(k, curve || k > 0 ? QColor(0, 0, 0) : QColor(90, 90, 90)));
    p.drawLine(QPointF(x, top), QPointF(x + 30, top));
    p.setPen(Qt::black);
    const QString label = text(map.levels[k].label);
    p.drawText(QPointF(x + 36, top + metrics.ascent() / 2 - 1), label);
    x += 36 + metrics.horizontalAdvance(label) + 24;
  }
}

void drawMark(QPainter& p, const Frame& f, const HeatMap& map) {
  if (!map.marked) return;
  const QPointF at = f.at(map.markX, map.markY);
  p.setPen(QPen(Qt::black, 2.0));
  p.setBrush(Qt::white);
  p.drawEllipse(at, 7, 7);
  p.drawText(at + QPointF(11, -9), text(map.markLabel));
}

}  // namespace

namespace picture {

double edge(const std::vector<double>& centres, std::size_t i) {
  if (centres.size() == 1) return centres[0] + (i == 0 ? -0.5 : 0.5);
  if (i == 0) return centres[0] - 0.5 * (centres[1] - centres[0]);
  if (i == centres.size()) return centres[i - 1] + 0.5 * (centres[i - 1] - centres[i - 2]);
  return 0.5 * (centres[i - 1] + centres[i]);
}

Frame frameOf(const HeatMap& map, const Range& range) {
  const bool curve = map.y.empty();
  Frame f{QRectF(110, 90, kWidth - (curve ? 150 : 300), kHeight - 170), edge(map.x, 0),
          edge(map.x, map.x.size()), 0, 0};
  if (curve) {
    const std::vector<double> ticks = niceTicks(range.low, range.high, 6);
    f.x0 = map.x.front();
    f.x1 = map.x.back();
    f.y0 = std::min(range.low, ticks.front());
    f.y1 = std::max(range.high, ticks.back());
  } else {
    f.y0 = edge(map.y, 0);
    f.y1 = edge(map.y, map.y.size());
  }
  return f;
}

}  // namespace picture

namespace {

void paint(QPainter& p, const HeatMap& map) {
  p.setRenderHint(QPainter::Antialiasing, true);
  p.fillRect(QRectF(0, 0, kWidth, kHeight), Qt::white);
  QFont font("DejaVu Sans");
  font.setPixelSize(15);
  p.setFont(font);
  const bool curve = map.y.empty();
  const Range range = picture::valueRange(map);
  const Frame f = picture::frameOf(map, range);
  p.setPen(Qt::black);
  QFont titleFont = font;
  titleFont.setPixelSize(19);
  titleFont.setBold(true);
  p.setFont(titleFont);
  p.drawText(QPointF(f.plot.left(), 36), text(map.title));
  p.setFont(font);
  drawLegend(p, map, f.plot.left() + 15, 64, curve);
  if (curve) {
    drawCurve(p, f, map);
  } else {
    drawCells(p, f, map, range);
    drawColourBar(p, QRectF(f.plot.right() + 60, f.plot.top() + 20, 26, f.plot.height() - 20), map,
                  range);
  }
  drawMark(p, f, map);
  drawAxes(p, f, map);
}

void check(const HeatMap& map) {
  const std::size_t cells = map.x.size() * std::max<std::size_t>(1, map.y.size());
  if (map.x.empty() || map.values.size() != cells)
    throw std::invalid_argument("heat map: the values do not fit the axes");
}

}  // namespace

void paintHeatMap(QPainter& painter, const HeatMap& map) {
  check(map);
  paint(painter, map);
}

long heatMapCellAt(const HeatMap& map, double px, double py) {
  if (map.x.empty()) return -1;
  const Frame f = picture::frameOf(map, picture::valueRange(map));
  const QPointF p(px, py);
  if (!f.plot.contains(p)) return -1;
  const double x = f.x0 + (p.x() - f.plot.left()) / f.plot.width() * (f.x1 - f.x0);
  const double y = f.y0 + (f.plot.bottom() - p.y()) / f.plot.height() * (f.y1 - f.y0);
  const auto index = [](const std::vector<double>& centres, double v) {
    std::size_t k = 0;
    while (k + 1 < centres.size() && picture::edge(centres, k + 1) <= v) ++k;
    return k;
  };
  if (map.y.empty()) return static_cast<long>(index(map.x, x));
  return static_cast<long>(index(map.x, x) + map.x.size() * index(map.y, y));
}

HeatMapPoint heatMapPointAt(const HeatMap& map, double x, double y) {
  const QPointF p = picture::frameOf(map, picture::valueRange(map)).at(x, y);
  return {p.x(), p.y()};
}

std::string heatMapPng(const HeatMap& map) {
  check(map);
  picture::ensureGuiApplication();
  QImage image(kWidth, kHeight, QImage::Format_RGB32);
  {
    QPainter painter(&image);
    paint(painter, map);
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) throw std::runtime_error("cannot encode the PNG");
  return bytes.toStdString();
}

std::string heatMapSvg(const HeatMap& map) {
  check(map);
  picture::ensureGuiApplication();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator generator;
  generator.setOutputDevice(&buffer);
  generator.setSize(QSize(kWidth, kHeight));
  generator.setViewBox(QRect(0, 0, kWidth, kHeight));
  generator.setTitle(QString::fromStdString(map.title));
  {
    QPainter painter(&generator);
    if (!painter.isActive()) throw std::runtime_error("cannot draw the SVG");
    paint(painter, map);
  }
  return bytes.toStdString();
}

namespace picture {

void ensureGuiApplication() {
  if (QCoreApplication::instance() != nullptr) return;
  static int argc = 3;
  static char name[] = "tipover", option[] = "-platform", platform[] = "offscreen";
  static char* argv[] = {name, option, platform, nullptr};
  const QtMessageHandler previous = qInstallMessageHandler(quiet);
  static QGuiApplication application(argc, argv);
  qInstallMessageHandler(previous);
}

}  // namespace picture

}  // namespace tipover
