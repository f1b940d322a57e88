// The PDF report's robot drawing draws a mesh as its file's triangles, as the 3D view's
// renderer does, not as the box of its bounds: a hand-made tetrahedron's four triangles placed
// by the shape's transform, in the shape's colour or the file's material colour, and a mesh
// file's every triangle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "report_internal.hpp"

namespace tipover::picture {
namespace {

// A tetrahedron's 4 triangles, 10 floats a vertex (position, normal, colour).
MeshData tetrahedron(bool materialColour) {
  const Eigen::Vector3f p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int triangles[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  MeshData mesh;
  mesh.hasMaterialColor = materialColour;
  for (const auto& t : triangles)
    for (const int k : t)
      mesh.vertices.insert(mesh.vertices.end(),
                           {p[k].x(), p[k].y(), p[k].z(), 0, 0, 1, 0.2f, 0.4f, 0.6f, 1.0f});
  mesh.boundsMax = Eigen::Vector3f::Ones();
  return mesh;
}

TEST(ReportFaces, AMeshIsItsTrianglesPlacedByTheShape) {
  Eigen::Affine3f placed = Eigen::Translation3f(0.5f, -1.0f, 2.0f) *
                           Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()) * Eigen::Scaling(2.0f);
  std::vector<Face> faces;
  const QColor urdf(10, 200, 30);
  const MeshData mesh = tetrahedron(false);
  meshFaces(placed.matrix(), mesh, urdf, faces);
  ASSERT_EQ(faces.size(), 4u);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    ASSERT_EQ(faces[f].corners.size(), 3u);
    EXPECT_EQ(faces[f].colour, urdf);
    for (std::size_t c = 0; c < 3; ++c) {
      const float* v = &mesh.vertices[(3 * f + c) * MeshData::kFloatsPerVertex];
      EXPECT_TRUE(faces[f].corners[c].isApprox(placed * Eigen::Vector3f(v[0], v[1], v[2])));
    }
  }
  // The tetrahedron's triangles, not a box's six quads: its far corner (1, 1, 1) is no corner.
  for (const Face& face : faces)
    for (const Eigen::Vector3f& corner : face.corners)
      EXPECT_GT((corner - placed * Eigen::Vector3f::Ones()).norm(), 0.5f);
}

TEST(ReportFaces, TheFilesMaterialColourIsKept) {
  std::vector<Face> faces;
  meshFaces(Eigen::Matrix4f::Identity(), tetrahedron(true), QColor(10, 200, 30), faces);
  ASSERT_EQ(faces.size(), 4u);
  EXPECT_EQ(faces[0].colour, QColor::fromRgbF(0.2f, 0.4f, 0.6f, 1.0f));
}

TEST(ReportFaces, ASceneMeshIsEveryTriangleOfItsFile) {
  const std::string path = std::string(TIPOVER_TEST_MODELS_DIR) + "/meshes/pkg_a/meshes/part.stl";
  std::string problem;
  const auto mesh = readMesh(path, problem);
  ASSERT_TRUE(mesh.has_value()) << problem;
  studio::Scene scene;
  studio::SceneShape shape;
  shape.kind = studio::SceneShape::Kind::Mesh;
  shape.meshPath = path;
  scene.shapes.push_back(shape);
  EXPECT_EQ(static_cast<int>(sceneFaces(scene).size()), mesh->vertexCount() / 3);
  // A mesh that cannot be read draws nothing.
  scene.shapes[0].meshPath = path + ".missing";
  EXPECT_TRUE(sceneFaces(scene).empty());
}

}  // namespace
}  // namespace tipover::picture
