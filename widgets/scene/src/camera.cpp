#include "tipover/scene/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace tipover::studio {

namespace {
constexpr float kPi = 3.14159265358979f;
constexpr float kMaxPitch = 0.5f * kPi - 1e-3f;  // straight down, without a degenerate up vector
}  // namespace

Camera Camera::framing(const Eigen::Vector3f& center, float radius, Preset preset, float aspect) {
  Camera camera;
  camera.target = center;
  // The narrower of the two fields of view decides: tan(fovX / 2) = aspect · tan(fovY / 2).
  const float halfY = 0.5f * camera.fieldOfViewY;
  const float half = std::min(halfY, std::atan(std::max(0.1f, aspect) * std::tan(halfY)));
  camera.distance = 1.15f * radius / std::sin(half);
  switch (preset) {
    case Preset::Perspective:
      camera.yaw = -0.75f;
      camera.pitch = 0.42f;
      break;
    case Preset::Top:
      camera.yaw = kPi;
      camera.pitch = kMaxPitch;
      break;  // front (+x) up
    case Preset::Side:
      camera.yaw = -0.5f * kPi;
      camera.pitch = 0.0f;
      break;
    case Preset::Front:
      camera.yaw = 0.0f;
      camera.pitch = 0.0f;
      break;
  }
  return camera;
}

Eigen::Vector3f Camera::eye() const {
  // yaw 0: the eye is on +x, looking back along −x at the robot's front.
  const Eigen::Vector3f direction(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                  std::sin(pitch));
  return target + distance * direction;
}

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f forward = (target - eye()).normalized();
  // Looking straight down, "up" on the screen is +x of W (the robot's front at heading 0).
  const Eigen::Vector3f worldUp =
      std::abs(forward.z()) > 0.999f
          ? Eigen::Vector3f(std::cos(yaw + kPi), std::sin(yaw + kPi), 0.0f)
          : Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f right = forward.cross(worldUp).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.row(0).head<3>() = right;
  m.row(1).head<3>() = up;
  m.row(2).head<3>() = -forward;
  m.topRightCorner<3, 1>() = -(m.topLeftCorner<3, 3>() * eye());
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float nearPlane = std::max(0.01f, 0.02f * distance);
  const float farPlane = 50.0f * distance + 10.0f;
  const float f = 1.0f / std::tan(0.5f * fieldOfViewY);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
  m(2, 3) = 2.0f * farPlane * nearPlane / (nearPlane - farPlane);
  m(3, 2) = -1.0f;
  return m;
}

void Camera::orbit(float dx, float dy) {
  yaw -= 0.01f * dx;
  pitch = std::clamp(pitch + 0.01f * dy, -kMaxPitch, kMaxPitch);
}

void Camera::pan(float dx, float dy, int viewportHeight) {
  const float metresPerPixel =
      2.0f * distance * std::tan(0.5f * fieldOfViewY) / std::max(1, viewportHeight);
  const Eigen::Matrix4f v = view();
  const Eigen::Vector3f right = v.row(0).head<3>();
  const Eigen::Vector3f up = v.row(1).head<3>();
  target += metresPerPixel * (-dx * right + dy * up);
}

void Camera::zoom(float factor) { distance = std::clamp(distance * factor, 0.05f, 100.0f); }

std::optional<Eigen::Vector2f> Camera::project(const Eigen::Vector3f& point, int width,
                                               int height) const {
  const Eigen::Vector4f clip =
      projection(static_cast<float>(width) / std::max(1, height)) * view() * point.homogeneous();
  if (clip.w() <= 1e-6f) return std::nullopt;
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  return Eigen::Vector2f(0.5f * (ndc.x() + 1.0f) * width, 0.5f * (1.0f - ndc.y()) * height);
}

}  // namespace tipover::studio
