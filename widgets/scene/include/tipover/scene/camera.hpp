// An orbit camera around a target point in frame W (z up): yaw about z, pitch above the
// horizon, distance from the target; perspective projection. Plain Eigen, no OpenGL.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace tipover::studio {

struct Camera {
  enum class Preset { Perspective, Top, Side, Front };

  Eigen::Vector3f target = Eigen::Vector3f(0.0f, 0.0f, 0.4f);  // m
  float yaw = -0.9f;          // rad, 0 looks along −x (from the front)
  float pitch = 0.45f;        // rad above the horizon
  float distance = 2.5f;      // m
  float fieldOfViewY = 0.7f;  // rad

  // A camera looking at a sphere (centre, radius m) from one of the standard directions, the
  // whole sphere inside a view of that aspect (width / height: a tall view is fitted across).
  [[nodiscard]] static Camera framing(const Eigen::Vector3f& center, float radius, Preset preset,
                                      float aspect = 1.0f);

  [[nodiscard]] Eigen::Vector3f eye() const;
  [[nodiscard]] Eigen::Matrix4f view() const;
  [[nodiscard]] Eigen::Matrix4f projection(float aspect) const;

  // Drag by (dx, dy) pixels: orbit, or pan in the view plane; zoom by a factor.
  void orbit(float dx, float dy);
  void pan(float dx, float dy, int viewportHeight);
  void zoom(float factor);

  // Where a point of W lands in a viewport (pixels, origin top left); empty behind the eye.
  [[nodiscard]] std::optional<Eigen::Vector2f> project(const Eigen::Vector3f& point, int width,
                                                       int height) const;
};

}  // namespace tipover::studio
