// The drawings of the report's first page (private to tipover_picture), each into a rectangle
// of the painter's page, in points.
#pragma once

#include <QPainter>
#include <QRectF>

#include "tipover/picture/report_pdf.hpp"

namespace tipover::picture {

// A perspective view of the robot's shapes, the ground and the support polygon coloured by
// margin, the COM with its plumb line and the ZMP (the scene the 3D view draws, projected).
void drawRobotView(QPainter& painter, const QRectF& box, const ReportInput& input);
// The support polygon from above (frame M): axes coloured by margin with their names and TOM,
// the COM's ground projection, the ZMP and the centroid.
void drawPolygonView(QPainter& painter, const QRectF& box, const ReportInput& input);
// One bar per axis from 0 to its TOM, with TOM_2, TOM_1 and 0 marked.
void drawTomBars(QPainter& painter, const QRectF& box, const ReportInput& input);
// The run's TOM per axis and √σ against time, the reported instant marked; a note for one
// state.
void drawHistory(QPainter& painter, const QRectF& box, const ReportInput& input);

// The k-th axis's colour in the charts.
[[nodiscard]] QColor axisColour(int k);

}  // namespace tipover::picture
