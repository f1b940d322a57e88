#include <QMouseEvent>
#include <QPainter>

#include "tipover/picture/heat_map_painter.hpp"
#include "tipover/widgets/map_panel.hpp"

namespace tipover::studio {

HeatMapView::HeatMapView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 200);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HeatMapView::setMap(const HeatMap& map) {
  map_ = map;
  shown_ = true;
  update();
}

void HeatMapView::clear() {
  shown_ = false;
  update();
}

QTransform HeatMapView::toWidget() const {
  // The picture scaled uniformly to fit, centred.
  const double scale = std::min(width() / static_cast<double>(kHeatMapWidth),
                                height() / static_cast<double>(kHeatMapHeight));
  QTransform t;
  t.translate((width() - scale * kHeatMapWidth) / 2.0, (height() - scale * kHeatMapHeight) / 2.0);
  t.scale(scale, scale);
  return t;
}

QPointF HeatMapView::cellCentre(std::size_t i, std::size_t j) const {
  const double y = map_.y.empty() ? map_.values[i] : map_.y[j];
  const HeatMapPoint p = heatMapPointAt(map_, map_.x[i], y);
  return toWidget().map(QPointF(p.px, p.py));
}

void HeatMapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (!shown_) {
    p.drawText(rect(), Qt::AlignCenter, tr("Choose the axes and press Compute."));
    return;
  }
  p.setTransform(toWidget());
  paintHeatMap(p, map_);
}

void HeatMapView::mousePressEvent(QMouseEvent* event) {
  if (!shown_ || event->button() != Qt::LeftButton) return;
  const QPointF at = toWidget().inverted().map(event->position());
  const long cell = heatMapCellAt(map_, at.x(), at.y());
  if (cell >= 0) emit cellClicked(cell);
}

}  // namespace tipover::studio
