#include <algorithm>

#include "tipover/scene/scene.hpp"

namespace tipover::studio {

namespace {

const Color kTrailColor(0.15f, 0.30f, 0.75f, 1.0f);
const Color kGhostColor(0.85f, 0.25f, 0.25f, 0.35f);
constexpr std::size_t kTrailSegments = 150;  // at most, evenly spaced over the path

// A point of the ground plane (frame S, m) in W, lifted by `lift` along the ground's normal.
Eigen::Vector3f onGround(const Scene& scene, const Eigen::Vector2f& inS, float lift) {
  const Eigen::Matrix3f r = scene.ground.topLeftCorner<3, 3>();
  return scene.ground.topRightCorner<3, 1>() + r * Eigen::Vector3f(inS.x(), inS.y(), lift);
}

}  // namespace

void addTravel(Scene& scene, const std::vector<Eigen::Vector2f>& path, int current) {
  if (current < 0 || current >= static_cast<int>(path.size())) return;
  const Eigen::Vector2f here = path[static_cast<std::size_t>(current)];
  scene.groundScroll = here;
  const auto last = static_cast<std::size_t>(current);
  const std::size_t stride = std::max<std::size_t>(1, last / kTrailSegments);
  std::vector<std::size_t> corners;
  for (std::size_t k = 0; k < last; k += stride) corners.push_back(k);
  corners.push_back(last);
  for (std::size_t i = 1; i < corners.size(); ++i) {
    const Eigen::Vector2f from = path[corners[i - 1]] - here;
    const Eigen::Vector2f to = path[corners[i]] - here;
    // Only the part of the path on the ground drawn.
    if (std::max(from.cwiseAbs().maxCoeff(), to.cwiseAbs().maxCoeff()) > scene.groundHalfSize)
      continue;
    scene.trail.push_back(
        {onGround(scene, from, 0.003f), onGround(scene, to, 0.003f), kTrailColor, 3.0f});
  }
}

void addGhost(Scene& scene, const Scene& other, const Eigen::Vector2f& offset, std::string label) {
  const Eigen::Vector3f shift = onGround(scene, offset, 0.0f) - onGround(scene, {0, 0}, 0.0f);
  GhostRobot ghost;
  for (SceneShape shape : other.shapes) {
    shape.transform.topRightCorner<3, 1>() += shift;
    shape.color = kGhostColor;
    ghost.shapes.push_back(std::move(shape));
  }
  const auto n = other.polygon.size();
  for (std::size_t i = 0; i < n && i < other.axisColors.size(); ++i)
    ghost.lines.push_back(
        {other.polygon[i] + shift, other.polygon[(i + 1) % n] + shift, other.axisColors[i], 4.0f});
  ghost.label = {other.boundsCenter + shift + Eigen::Vector3f(0, 0, other.boundsRadius),
                 std::move(label), kGhostColor};
  ghost.label.color[3] = 1.0f;
  scene.ghost = std::move(ghost);
  // The bounds hold both robots, so that a framing preset shows them.
  const Eigen::Vector3f otherCentre = other.boundsCenter + shift;
  const float apart = (otherCentre - scene.boundsCenter).norm();
  if (apart + other.boundsRadius <= scene.boundsRadius) return;
  const float radius = 0.5f * (apart + scene.boundsRadius + other.boundsRadius);
  if (apart > 0.0f)
    scene.boundsCenter +=
        (radius - scene.boundsRadius) / apart * (otherCentre - scene.boundsCenter);
  scene.boundsRadius = radius;
}

}  // namespace tipover::studio
