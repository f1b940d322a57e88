#include "tipover/core/parameters.hpp"

#include <cmath>
#include <string>

#include "tipover/core/errors.hpp"
#include "tipover/core/input_limits.hpp"

namespace tipover {
namespace {

[[noreturn]] void fail(ErrorKind kind, const std::string& key, const std::string& problem) {
  throw DescriptionError(kind, key, key + ": " + problem);
}

std::string indexed(const std::string& key, std::size_t index) {
  return key + "[" + std::to_string(index) + "]";
}

void requireFinite(double value, const std::string& key) {
  if (!std::isfinite(value)) fail(ErrorKind::OutOfRange, key, "not a finite number");
}

void requireFinite(const Vec3& value, const std::string& key) {
  for (int k = 0; k < 3; ++k) requireFinite(value[k], indexed(key, static_cast<std::size_t>(k)));
}

void checkGains(const Model& model, const Parameters& p) {
  if (static_cast<int>(p.jointGains.size()) != model.jointCount()) {
    fail(ErrorKind::WrongType, "gains.joints",
         "has " + std::to_string(p.jointGains.size()) + " values, the arm has " +
             std::to_string(model.jointCount()) + " joints");
  }
  for (std::size_t i = 0; i < p.jointGains.size(); ++i) {
    requireFinite(p.jointGains[i], indexed("gains.joints", i));
    if (p.jointGains[i] < 0.0)
      fail(ErrorKind::OutOfRange, indexed("gains.joints", i), "is negative");
  }
  requireFinite(p.platformGains, "gains.platform");
  if ((p.platformGains.array() < 0.0).any()) {
    fail(ErrorKind::OutOfRange, "gains.platform", "a gain is negative");
  }
  if (!p.ikJoints.empty() && static_cast<int>(p.ikJoints.size()) != model.jointCount()) {
    fail(ErrorKind::WrongType, "ik_joints",
         "has " + std::to_string(p.ikJoints.size()) + " flags, the arm has " +
             std::to_string(model.jointCount()) + " joints");
  }
}

void checkLimitsAndTerrain(const Parameters& p) {
  requireFinite(p.platformVelocityMin, "platform_velocity_limits.min");
  requireFinite(p.platformVelocityMax, "platform_velocity_limits.max");
  for (std::size_t k = 0; k < 3; ++k) {
    if (p.platformVelocityMin[static_cast<int>(k)] > p.platformVelocityMax[static_cast<int>(k)]) {
      fail(ErrorKind::OutOfRange, indexed("platform_velocity_limits.min", k), "is above max");
    }
  }
  requireFinite(p.terrain.rollingFriction, "rolling_friction");
  if (p.terrain.rollingFriction < 0.0)
    fail(ErrorKind::OutOfRange, "rolling_friction", "is negative");
  if (!(p.terrain.tractionCoefficient > 0.0) || !std::isfinite(p.terrain.tractionCoefficient)) {
    fail(ErrorKind::OutOfRange, "terrain.traction_coefficient", "must be positive");
  }
}

}  // namespace

const char* toString(AvoidanceScheme scheme) {
  switch (scheme) {
    case AvoidanceScheme::None:
      return "scheme 1: arm held";
    case AvoidanceScheme::ArmAdjustment:
      return "scheme 2: arm adjustment";
    case AvoidanceScheme::ArmAndPlatform:
      return "scheme 3: arm and platform velocity";
  }
  return "unknown";
}

const char* toString(PlatformStepAxes axes) {
  switch (axes) {
    case PlatformStepAxes::Forward:
      return "forward";
    case PlatformStepAxes::ForwardAndYaw:
      return "forward_and_yaw";
    case PlatformStepAxes::All:
      return "all";
  }
  return "unknown";
}

Vec3 platformStepMask(PlatformStepAxes axes) {
  switch (axes) {
    case PlatformStepAxes::Forward:
      return Vec3(1.0, 0.0, 0.0);
    case PlatformStepAxes::ForwardAndYaw:
      return Vec3(1.0, 0.0, 1.0);
    case PlatformStepAxes::All:
      return Vec3(1.0, 1.0, 1.0);
  }
  return Vec3::Zero();
}

Parameters defaultParameters(const Model& model) {
  Parameters parameters;
  parameters.jointGains.assign(static_cast<std::size_t>(model.jointCount()), kDefaultJointGain);
  return parameters;
}

std::vector<int> avoidanceJoints(const Parameters& parameters) {
  std::vector<int> joints;
  for (std::size_t i = 0; i < parameters.jointGains.size(); ++i)
    if (parameters.jointGains[i] > 0.0) joints.push_back(static_cast<int>(i));
  return joints;
}

void validateParameters(const Model& model, const Parameters& parameters) {
  const Parameters& p = parameters;
  requireFinite(p.margins.tom1, "margins.tom1");
  requireFinite(p.margins.tom2, "margins.tom2");
  if (!(p.margins.tom2 < p.margins.tom1)) {
    fail(ErrorKind::OutOfRange, "margins.tom2",
         limits::shown(p.margins.tom2) + " must be below margins.tom1 (" +
             limits::shown(p.margins.tom1) + ")");
  }
  checkGains(model, p);
  checkLimitsAndTerrain(p);
  const int scheme = static_cast<int>(p.scheme);
  if (scheme < 1 || scheme > 3) fail(ErrorKind::OutOfRange, "scheme", "must be 1, 2 or 3");
  requireFinite(p.period, "time_step");
  if (p.period <= 0.0) fail(ErrorKind::OutOfRange, "time_step", "must be positive");
  requireFinite(p.armOptimalRate, "avoidance.arm_optimal_rate");
  if (p.armOptimalRate < 0.0)
    fail(ErrorKind::OutOfRange, "avoidance.arm_optimal_rate", "is negative");
  if (!(p.avoidanceAccelerationLimit > 0.0)) {
    fail(ErrorKind::OutOfRange, "avoidance.acceleration_limit", "must be positive");
  }
  requireFinite(p.platformAccelerationLimit, "platform_acceleration_limits");
  if (!(p.platformAccelerationLimit.array() > 0.0).all()) {
    fail(ErrorKind::OutOfRange, "platform_acceleration_limits", "must be positive");
  }
  requireFinite(p.platformJerkLimit, "platform_jerk_limits");
  if (!(p.platformJerkLimit.array() > 0.0).all())
    fail(ErrorKind::OutOfRange, "platform_jerk_limits", "must be positive");
  if (!std::isfinite(p.horizon) || p.horizon < 0.0) {
    fail(ErrorKind::OutOfRange, "horizon", "must be a finite number >= 0");
  }
}

}  // namespace tipover
