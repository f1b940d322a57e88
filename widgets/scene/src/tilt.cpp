#include "tipover/scene/tilt.hpp"

#include <Eigen/Geometry>

namespace tipover::studio {

void tiltAboutAxis(Scene& scene, int axis, float angle) {
  const int n = static_cast<int>(scene.polygon.size());
  if (axis < 0 || axis >= n || n < 3) return;
  const Eigen::Vector3f a = scene.polygon[static_cast<std::size_t>(axis)];
  const Eigen::Vector3f b = scene.polygon[static_cast<std::size_t>((axis + 1) % n)];
  const Eigen::Vector3f along = (b - a).normalized();
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& v : scene.polygon) centroid += v;
  centroid /= static_cast<float>(n);
  // Outward, in the ground's plane: away from the centroid, across the axis.
  Eigen::Vector3f outward = (a - centroid) - (a - centroid).dot(along) * along;
  // About `along`, a point above the axis turns towards along × up; flip the sign if that is
  // inwards.
  const Eigen::Vector3f up = scene.ground.block<3, 1>(0, 2);
  const float sign = along.cross(up).dot(outward) >= 0.0f ? 1.0f : -1.0f;
  Eigen::Affine3f turn =
      Eigen::Translation3f(a) * Eigen::AngleAxisf(sign * angle, along) * Eigen::Translation3f(-a);
  for (SceneShape& shape : scene.shapes) shape.transform = turn.matrix() * shape.transform;
  for (SceneLine& line : scene.lines) {
    line.from = turn * line.from;
    line.to = turn * line.to;
  }
  scene.com = turn * scene.com;
  scene.boundsCenter = turn * scene.boundsCenter;
}

}  // namespace tipover::studio
