// The drawings of the report's first page (private to tipover_picture), each into a rectangle
// of the painter's page, in points.
#pragma once

#include <Eigen/Core>
#include <QColor>
#include <QPainter>
#include <QRectF>
#include <vector>

#include "tipover/loader/mesh.hpp"
#include "tipover/picture/report_pdf.hpp"
#include "tipover/scene/scene.hpp"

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

// A face of the robot's drawing, in W: its corners and colour.
struct Face {
  std::vector<Eigen::Vector3f> corners;
  QColor colour;
};
// Every shape's faces: boxes, cylinders (16-sided prisms) and spheres (8 × 6 quads) from the
// unit shapes, a mesh as its file's triangles (in the file's material colours where it has
// them, else the shape's); none for a mesh that cannot be read.
[[nodiscard]] std::vector<Face> sceneFaces(const studio::Scene& scene);
// The triangles of `mesh` placed by `t`, appended to `faces`.
void meshFaces(const Eigen::Matrix4f& t, const MeshData& mesh, const QColor& colour,
               std::vector<Face>& faces);

// The k-th axis's colour in the charts.
[[nodiscard]] QColor axisColour(int k);

}  // namespace tipover::picture
