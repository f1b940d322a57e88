// A legend drawn as one line of text, each entry a bullet in the colour of what it names and
// its words: the 3D view's and the polygon view's legends.
#pragma once

#include <QColor>
#include <QFontMetricsF>
#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QString>

namespace tipover::studio {

class LegendLine {
 public:
  // Starts at `baseline` (the left end of the text's baseline) in the painter's font.
  LegendLine(QPainter& painter, QPointF baseline)
      : painter_(painter), metrics_(painter.font()), start_(baseline), at_(baseline) {}

  void add(const QString& bullet, const QColor& color, const QString& words) {
    painter_.setPen(color);
    painter_.drawText(at_, bullet);
    at_.rx() += metrics_.horizontalAdvance(bullet + " ");
    painter_.setPen(kWordsColor);
    painter_.drawText(at_, words);
    at_.rx() += metrics_.horizontalAdvance(words + "   ");
  }

  // The box the entries so far take, with a 2 px margin.
  [[nodiscard]] QRectF box() const {
    return {start_.x() - 2, start_.y() - metrics_.ascent() - 2, at_.x() - start_.x() + 4,
            metrics_.height() + 4};
  }

  static constexpr QColor kWordsColor{40, 40, 48};

 private:
  QPainter& painter_;
  QFontMetricsF metrics_;
  QPointF start_;
  QPointF at_;
};

}  // namespace tipover::studio
