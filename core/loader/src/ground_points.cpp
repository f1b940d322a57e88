#include "ground_points.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "tipover/loader/mesh.hpp"

namespace tipover::detail {
namespace {

// Every vertex of the mesh file (the loader's one mesh reader, tipover/loader/mesh.hpp).
std::vector<Vec3> meshVertices(const std::string& path) {
  std::vector<Vec3> vertices;
  std::string problem;
  if (path.empty()) return vertices;
  const std::optional<MeshData> mesh = readMesh(path, problem);
  if (!mesh) return vertices;
  for (int v = 0; v < mesh->vertexCount(); ++v) {
    const float* p = &mesh->vertices[static_cast<std::size_t>(v * MeshData::kFloatsPerVertex)];
    vertices.emplace_back(p[0], p[1], p[2]);
  }
  return vertices;
}

// The candidate points of a shape in its own frame: those that can be lowest.
std::vector<Vec3> candidates(const VisualGeometry& shape, const Vec3& downInShape,
                             double tolerance) {
  switch (shape.kind) {
    case VisualGeometry::Kind::Sphere:
      return {shape.radius * downInShape};
    case VisualGeometry::Kind::Cylinder: {
      // An axle level with the ground within `tolerance` over the length leaves the whole tread
      // line lowest: its middle. Otherwise the lowest rim point, on the end face nearer the
      // ground, out along the radial part of −z; standing on a face, that face's centre.
      const Vec3 axis = Vec3::UnitZ();
      const double along = downInShape.dot(axis);
      if (shape.length * std::abs(along) < tolerance) return {shape.radius * downInShape};
      const Vec3 radial = downInShape - along * axis;
      const Vec3 end = (along > 0.0 ? 0.5 : -0.5) * shape.length * axis;
      return {radial.norm() > 1e-9 ? Vec3(end + shape.radius * radial.normalized()) : end};
    }
    case VisualGeometry::Kind::Box: {
      std::vector<Vec3> corners;
      for (int c = 0; c < 8; ++c) {
        corners.push_back(0.5 * Vec3((c & 1) ? shape.size.x() : -shape.size.x(),
                                     (c & 2) ? shape.size.y() : -shape.size.y(),
                                     (c & 4) ? shape.size.z() : -shape.size.z()));
      }
      return corners;
    }
    case VisualGeometry::Kind::Mesh: {
      std::vector<Vec3> vertices = meshVertices(shape.meshPath);
      for (Vec3& v : vertices) v = v.cwiseProduct(shape.meshScale);
      return vertices;
    }
  }
  return {};
}

}  // namespace

std::vector<Vec3> lowestPoints(const VisualGeometry& shape, const Pose& shapeFrame,
                               double tolerance) {
  const Pose placed = shapeFrame.compose(shape.origin);
  const Vec3 downInShape = placed.rotation.transpose() * -Vec3::UnitZ();
  std::vector<Vec3> points = candidates(shape, downInShape, tolerance);
  for (Vec3& p : points) p = placed.apply(p);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& p : points) lowest = std::min(lowest, p.z());
  std::erase_if(points, [&](const Vec3& p) { return p.z() > lowest + tolerance; });
  return points;
}

}  // namespace tipover::detail
