// The report's robot drawings: the scene of the 3D view (tipover/scene/scene.hpp) projected by
// its orbit camera and painted back to front, and the support polygon from above.
#include <Eigen/Geometry>
#include <QPainterPath>
#include <QPolygonF>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "report_internal.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/loader/mesh.hpp"
#include "tipover/scene/camera.hpp"
#include "tipover/scene/scene.hpp"

namespace tipover::picture {
namespace {

using Eigen::Vector3f;
using studio::Camera;
using studio::Scene;
using studio::SceneShape;

QColor qColour(const studio::Color& c) { return QColor::fromRgbF(c[0], c[1], c[2], c[3]); }

Vector3f apply(const Eigen::Matrix4f& t, const Vector3f& p) {
  return (t * p.homogeneous()).head<3>();
}

// A box between `low` and `high` in the shape's frame: six faces.
void boxFaces(const Eigen::Matrix4f& t, const Vector3f& low, const Vector3f& high,
              const QColor& colour, std::vector<Face>& faces) {
  std::array<Vector3f, 8> c;
  for (int k = 0; k < 8; ++k)
    c[k] = apply(t, Vector3f(k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(),
                             k & 4 ? high.z() : low.z()));
  constexpr int kQuads[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& q : kQuads) faces.push_back({{c[q[0]], c[q[1]], c[q[2]], c[q[3]]}, colour});
}

// The unit cylinder (radius 1, length 1 along z, centred) as a 16-sided prism.
void cylinderFaces(const Eigen::Matrix4f& t, const QColor& colour, std::vector<Face>& faces) {
  constexpr int kSides = 16;
  Face bottom{{}, colour}, top{{}, colour};
  for (int k = 0; k < kSides; ++k) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * k / kSides;
    const float a1 = 2.0f * std::numbers::pi_v<float> * (k + 1) / kSides;
    const Vector3f p0(std::cos(a0), std::sin(a0), 0.0f), p1(std::cos(a1), std::sin(a1), 0.0f);
    const Vector3f h(0.0f, 0.0f, 0.5f);
    faces.push_back(
        {{apply(t, p0 - h), apply(t, p1 - h), apply(t, p1 + h), apply(t, p0 + h)}, colour});
    bottom.corners.push_back(apply(t, p0 - h));
    top.corners.push_back(apply(t, p0 + h));
  }
  faces.push_back(bottom);
  faces.push_back(top);
}

// The unit sphere as 8 × 6 quads.
void sphereFaces(const Eigen::Matrix4f& t, const QColor& colour, std::vector<Face>& faces) {
  constexpr int kAround = 8, kUp = 6;
  const auto point = [&](int i, int j) {
    const float a = 2.0f * std::numbers::pi_v<float> * i / kAround;
    const float b = std::numbers::pi_v<float> * (static_cast<float>(j) / kUp - 0.5f);
    return apply(t, Vector3f(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)));
  };
  for (int i = 0; i < kAround; ++i)
    for (int j = 0; j < kUp; ++j)
      faces.push_back(
          {{point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)}, colour});
}

}  // namespace

void meshFaces(const Eigen::Matrix4f& t, const MeshData& mesh, const QColor& colour,
               std::vector<Face>& faces) {
  const std::vector<float>& v = mesh.vertices;
  constexpr int kStride = MeshData::kFloatsPerVertex;
  const auto corner = [&](std::size_t vertex) {
    return apply(t,
                 Vector3f(v[vertex * kStride], v[vertex * kStride + 1], v[vertex * kStride + 2]));
  };
  const auto colourOf = [&](std::size_t vertex) {
    if (!mesh.hasMaterialColor) return colour;
    const float* c = &v[vertex * kStride + 6];
    return QColor::fromRgbF(c[0], c[1], c[2], c[3]);
  };
  const auto triangles = static_cast<std::size_t>(mesh.vertexCount() / 3);
  for (std::size_t k = 0; k < triangles; ++k)
    faces.push_back({{corner(3 * k), corner(3 * k + 1), corner(3 * k + 2)}, colourOf(3 * k)});
}

std::vector<Face> sceneFaces(const Scene& scene) {
  std::vector<Face> faces;
  for (const SceneShape& shape : scene.shapes) {
    const QColor colour = qColour(shape.color);
    switch (shape.kind) {
      case SceneShape::Kind::Box:
        boxFaces(shape.transform, Vector3f::Constant(-0.5f), Vector3f::Constant(0.5f), colour,
                 faces);
        break;
      case SceneShape::Kind::Cylinder:
        cylinderFaces(shape.transform, colour, faces);
        break;
      case SceneShape::Kind::Sphere:
        sphereFaces(shape.transform, colour, faces);
        break;
      case SceneShape::Kind::Mesh: {
        std::string problem;
        if (const auto mesh = readMesh(shape.meshPath, problem))
          meshFaces(shape.transform, *mesh, colour, faces);
        break;
      }
    }
  }
  return faces;
}

namespace {

// Projects points of W into the box, the camera framing the robot.
struct Projector {
  Camera camera;
  QRectF box;
  Eigen::Matrix4f view;

  [[nodiscard]] std::optional<QPointF> at(const Vector3f& p) const {
    const auto pixel =
        camera.project(p, static_cast<int>(box.width()), static_cast<int>(box.height()));
    if (!pixel) return std::nullopt;
    return QPointF(box.left() + (*pixel).x(), box.top() + (*pixel).y());
  }
  [[nodiscard]] float depth(const Vector3f& p) const { return -apply(view, p).z(); }
};

// Lambert shading towards the eye, so that faces facing the viewer are lightest.
QColor shaded(const Face& face, const Vector3f& eye) {
  const Vector3f& a = face.corners[0];
  const Vector3f n = (face.corners[1] - a).cross(face.corners[2] - a).normalized();
  const float light = 0.45f + 0.55f * std::abs(n.dot((eye - a).normalized()));
  QColor c = face.colour;
  return QColor::fromRgbF(c.redF() * light, c.greenF() * light, c.blueF() * light, c.alphaF());
}

void drawFaces(QPainter& painter, const Projector& projector, std::vector<Face> faces) {
  const auto centre = [](const Face& f) {
    Vector3f sum = Vector3f::Zero();
    for (const Vector3f& p : f.corners) sum += p;
    return Vector3f(sum / static_cast<float>(f.corners.size()));
  };
  std::sort(faces.begin(), faces.end(), [&](const Face& a, const Face& b) {
    return projector.depth(centre(a)) > projector.depth(centre(b));
  });
  const Vector3f eye = projector.camera.eye();
  for (const Face& face : faces) {
    QPolygonF polygon;
    for (const Vector3f& p : face.corners)
      if (const auto q = projector.at(p)) polygon << *q;
    if (polygon.size() < 3) continue;
    const QColor colour = shaded(face, eye);
    painter.setPen(QPen(colour.darker(140), 0.3));
    painter.setBrush(colour);
    painter.drawPolygon(polygon);
  }
}

void drawGround(QPainter& painter, const Projector& projector, const Scene& scene) {
  const float h = scene.groundHalfSize;
  QPolygonF ground;
  for (const auto& [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}})
    if (const auto q = projector.at(apply(scene.ground, Vector3f(x, y, 0.0f)))) ground << *q;
  painter.setPen(QPen(QColor(170, 170, 170), 0.5));
  painter.setBrush(QColor(236, 236, 232));
  painter.drawPolygon(ground);
  const std::size_t n = scene.polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = projector.at(scene.polygon[i]), b = projector.at(scene.polygon[(i + 1) % n]);
    if (!a || !b) continue;
    painter.setPen(QPen(qColour(scene.axisColors[i]), 2.0));
    painter.drawLine(*a, *b);
  }
}

void drawMarks(QPainter& painter, const Projector& projector, const Scene& scene) {
  for (const studio::SceneLine& line : scene.lines) {
    const auto a = projector.at(line.from), b = projector.at(line.to);
    if (!a || !b) continue;
    painter.setPen(QPen(qColour(line.color), 0.8));
    painter.drawLine(*a, *b);
  }
  const auto dot = [&](const Vector3f& p, const QColor& colour, const QString& label) {
    const auto q = projector.at(p);
    if (!q) return;
    painter.setPen(QPen(Qt::black, 0.4));
    painter.setBrush(colour);
    painter.drawEllipse(*q, 2.5, 2.5);
    painter.drawText(*q + QPointF(4.0, -3.0), label);
  };
  dot(scene.com, QColor(30, 30, 30), "COM");
  dot(scene.zmp, QColor(200, 0, 200), "ZMP");
}

}  // namespace

void drawRobotView(QPainter& painter, const QRectF& box, const ReportInput& input) {
  const Scene scene =
      studio::buildScene(input.robot, input.parameters, input.state, input.workspace);
  Projector projector{
      Camera::framing(scene.boundsCenter, scene.boundsRadius, Camera::Preset::Perspective),
      box,
      {}};
  projector.view = projector.camera.view();
  painter.save();
  painter.setClipRect(box);
  painter.setFont(QFont("DejaVu Sans", 6));
  drawGround(painter, projector, scene);
  drawFaces(painter, projector, sceneFaces(scene));
  drawMarks(painter, projector, scene);
  painter.restore();
  painter.setPen(QPen(QColor(120, 120, 120), 0.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(box);
}

void drawPolygonView(QPainter& painter, const QRectF& box, const ReportInput& input) {
  const Model& model = input.robot.model;
  const Report& report = input.workspace.report;
  const std::vector<Vec2>& polygon = model.polygon();
  double extent = 0.05;
  for (const Vec2& p : polygon) extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
  extent = std::max({extent, std::abs(report.zmp.x()), std::abs(report.zmp.y())}) * 1.25;
  const QRectF plot = box.adjusted(40, 24, -40, -16);  // room for the axes' labels
  const double scale = std::min(plot.width(), plot.height()) / (2.0 * extent);
  // Frame M from above: x forward drawn up, y left drawn to the left.
  const auto at = [&](const Vec2& p) {
    return QPointF(plot.center().x() - p.y() * scale, plot.center().y() - p.x() * scale);
  };
  painter.save();
  painter.setClipRect(box);
  painter.setFont(QFont("DejaVu Sans", 6));
  painter.setPen(Qt::black);
  painter.drawText(box.adjusted(4, 2, -4, 0), Qt::AlignTop | Qt::AlignLeft,
                   "Support polygon from above (x forward: up)");
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const QPointF a = at(polygon[i]), b = at(polygon[(i + 1) % n]);
    const MarginBand band = marginBand(report.tom[i], input.parameters.margins);
    painter.setPen(QPen(qColour(studio::axisColor(band)), 2.0));
    painter.drawLine(a, b);
    painter.setPen(Qt::black);
    const QPointF middle = (a + b) / 2.0;
    const QPointF outward = middle - at(model.polygonCentroid());
    const double length = std::hypot(outward.x(), outward.y());
    const QPointF offset = length > 0.0 ? outward * (10.0 / length) : QPointF();
    painter.drawText(QRectF(middle + offset - QPointF(30, 8), QSizeF(60, 16)), Qt::AlignCenter,
                     QString::fromStdString(model.axisName(static_cast<int>(i)) + " " +
                                            reportNumber(report.tom[i], 0)));
  }
  // Three labels around points that may coincide: above right, below right, below left.
  const auto dot = [&](const Vec2& p, const QColor& colour, const QString& label, QPointF offset) {
    painter.setPen(QPen(Qt::black, 0.4));
    painter.setBrush(colour);
    painter.drawEllipse(at(p), 2.5, 2.5);
    painter.drawText(QRectF(at(p) + offset, QSizeF(40, 9)),
                     (offset.x() < 0 ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter, label);
  };
  dot(model.polygonCentroid(), QColor(255, 255, 255), "centroid", QPointF(-44, 2));
  dot(report.com.head<2>(), QColor(30, 30, 30), "COM", QPointF(4, -10));
  dot(report.zmp, QColor(200, 0, 200), "ZMP", QPointF(4, 2));
  painter.restore();
  painter.setPen(QPen(QColor(120, 120, 120), 0.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(box);
}

}  // namespace tipover::picture
