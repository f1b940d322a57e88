// validateScenario: every number of a scenario finite and within the model's limits, each
// problem one message naming its key.
#include <cmath>
#include <stdexcept>
#include <string>

#include "scenario_steps.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {
namespace {

std::string indexed(const std::string& name, std::size_t index) {
  return name + "[" + std::to_string(index) + "]";
}

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + ": not a finite number");
}

void requireFinite(const Vec3& value, const std::string& what) {
  for (int k = 0; k < 3; ++k) requireFinite(value[k], indexed(what, static_cast<std::size_t>(k)));
}

// A joint position vector of the right size, finite and within the joints' limits.
void requireJointPositions(const Model& model, const Eigen::VectorXd& q, const std::string& what) {
  if (q.size() != model.jointCount()) {
    throw std::invalid_argument(what + ": has " + std::to_string(q.size()) +
                                " values, the arm has " + std::to_string(model.jointCount()) +
                                " joints");
  }
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    const std::string label = indexed(what, static_cast<std::size_t>(i)) + " (" + joint.name + ")";
    requireFinite(q[i], label);
    if (q[i] < joint.lowerLimit || q[i] > joint.upperLimit) {
      throw std::invalid_argument(label + ": " + std::to_string(q[i]) + " is outside the limits [" +
                                  std::to_string(joint.lowerLimit) + ", " +
                                  std::to_string(joint.upperLimit) + "]");
    }
  }
}

}  // namespace

void validateScenario(const Model& model, const Scenario& scenario) {
  validateParameters(model, scenario.parameters);
  requireFinite(scenario.duration, "duration");
  if (scenario.duration < scenario.parameters.period)
    throw std::invalid_argument("duration: must be at least one time_step");
  if (stepCount(scenario) > kMaxSteps) {
    throw std::invalid_argument("duration: more than " + std::to_string(kMaxSteps) +
                                " steps of time_step; at most " + std::to_string(kMaxSteps) +
                                " are simulated");
  }

  try {
    validateState(model, scenario.initial);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("initial.") + error.what());
  }

  const ArmTask& arm = scenario.arm;
  double previousTime = 0.0;
  for (std::size_t w = 0; w < arm.waypoints.size(); ++w) {
    const std::string name = indexed("arm.waypoints", w);
    const JointWaypoint& waypoint = arm.waypoints[w];
    requireFinite(waypoint.time, name + ".time");
    if (waypoint.time <= previousTime) {
      throw std::invalid_argument(
          name + ".time: must be later than " +
          (w == 0 ? std::string("0 (the initial q)") : "the waypoint before"));
    }
    previousTime = waypoint.time;
    requireJointPositions(model, waypoint.q, name + ".q");
  }
  if (arm.kind == ArmTaskKind::JointTrajectory && arm.waypoints.empty())
    throw std::invalid_argument("arm.waypoints: a joint trajectory needs at least one waypoint");
  if (arm.kind == ArmTaskKind::ToolPath) {
    const ToolPath& path = arm.toolPath;
    requireFinite(path.center, "arm.center");
    requireFinite(path.amplitude, "arm.amplitude");
    requireFinite(path.angularFrequency, "arm.angular_frequency");
    requireFinite(path.phase, "arm.phase");
    requireFinite(arm.inverseKinematics.gain, "arm.gain");
    requireFinite(arm.inverseKinematics.damping, "arm.damping");
    if (arm.inverseKinematics.gain < 0.0) throw std::invalid_argument("arm.gain: is negative");
    if (!(arm.inverseKinematics.damping > 0.0))
      throw std::invalid_argument("arm.damping: must be positive");
  }

  const std::vector<VelocitySegment>& segments = scenario.platform.segments;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::string name = indexed("platform", s);
    requireFinite(segments[s].start, name + ".start");
    requireFinite(segments[s].velocity, name + ".velocity");
    requireFinite(segments[s].acceleration, name + ".acceleration");
    if (s == 0 && segments[s].start != 0.0)
      throw std::invalid_argument(name + ".start: the first piece must start at 0");
    if (s > 0 && segments[s].start <= segments[s - 1].start)
      throw std::invalid_argument(name + ".start: must be later than the piece before");
  }
  const Vec3 start = scenario.platform.velocity(0.0);
  const Parameters& limits = scenario.parameters;
  for (int k = 0; k < 3; ++k) {
    if (start[k] < limits.platformVelocityMin[k] || start[k] > limits.platformVelocityMax[k]) {
      throw std::invalid_argument(indexed("platform[0].velocity", static_cast<std::size_t>(k)) +
                                  ": " + std::to_string(start[k]) +
                                  " is outside the platform velocity limits [" +
                                  std::to_string(limits.platformVelocityMin[k]) + ", " +
                                  std::to_string(limits.platformVelocityMax[k]) + "]");
    }
  }
}

}  // namespace tipover
