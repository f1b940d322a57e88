#include "tipover/core/state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

// "q[2] (joint_3)"
std::string jointLabel(const char* vector, int index, const ArmJoint& joint) {
  return std::string(vector) + "[" + std::to_string(index) + "] (" + joint.name + ")";
}

// A joint value as the user reads it: degrees for a revolute joint, metres for a prismatic one.
std::string describe(double value, const ArmJoint& joint, bool rate) {
  char text[64];
  if (joint.type == JointType::Revolute) {
    std::snprintf(text, sizeof text, "%.6g rad%s (%.4g°%s)", value, rate ? "/s" : "",
                  degrees(value), rate ? "/s" : "");
  } else {
    std::snprintf(text, sizeof text, "%.6g m%s", value, rate ? "/s" : "");
  }
  return text;
}

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + ": not a finite number");
}

// One payload and tool wrench per tool, finite, masses not negative; named as in the state
// file (payload, tool_wrench for a one-tool robot; payloads.<link>, tool_wrenches.<link>).
void validateToolLoads(const Model& model, const State& state) {
  const auto others = static_cast<std::size_t>(model.toolCount() - 1);
  if (state.otherPayloads.size() != others || state.otherToolWrenches.size() != others) {
    throw std::invalid_argument(
        "payloads: " + std::to_string(state.otherPayloads.size() + 1) + " payloads and " +
        std::to_string(state.otherToolWrenches.size() + 1) + " tool wrenches for " +
        std::to_string(model.toolCount()) + " tools");
  }
  const bool keyed = model.toolCount() > 1;
  for (int t = 0; t < model.toolCount(); ++t) {
    const std::string& link = model.tools()[static_cast<std::size_t>(t)].link;
    const std::string payload = keyed ? "payloads." + link : std::string("payload");
    const std::string wrench = keyed ? "tool_wrenches." + link : std::string("tool_wrench");
    const Payload& p = payloadAt(state, t);
    requireFinite(p.mass, payload + ".mass");
    if (p.mass < 0.0) throw std::invalid_argument(payload + ".mass: is negative");
    for (int k = 0; k < 3; ++k)
      requireFinite(p.com[k], payload + ".com[" + std::to_string(k) + "]");
    for (int k = 0; k < 6; ++k)
      requireFinite(toolWrenchAt(state, t)[k], wrench + "[" + std::to_string(k) + "]");
  }
}

}  // namespace

State makeState(const Model& model) {
  const int n = model.jointCount();
  State state;
  state.q = Eigen::VectorXd::Zero(n);
  state.qd = Eigen::VectorXd::Zero(n);
  state.qdd = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    state.q[i] = std::clamp(0.0, model.joints()[i].lowerLimit, model.joints()[i].upperLimit);
  }
  state.payload = model.defaultPayload();
  const auto others = static_cast<std::size_t>(model.toolCount() - 1);
  state.otherPayloads.assign(others, Payload{});
  state.otherToolWrenches.assign(others, Vec6::Zero());
  return state;
}

void validateState(const Model& model, const State& state) {
  const int n = model.jointCount();
  const auto checkSize = [n](const Eigen::VectorXd& v, const char* name) {
    if (v.size() != n) {
      throw std::invalid_argument(std::string(name) + ": has " + std::to_string(v.size()) +
                                  " values, the arm has " + std::to_string(n) + " joints");
    }
  };
  checkSize(state.q, "q");
  checkSize(state.qd, "qd");
  checkSize(state.qdd, "qdd");
  for (int i = 0; i < n; ++i) {
    const ArmJoint& joint = model.joints()[i];
    requireFinite(state.q[i], jointLabel("q", i, joint));
    requireFinite(state.qd[i], jointLabel("qd", i, joint));
    requireFinite(state.qdd[i], jointLabel("qdd", i, joint));
    if (state.q[i] < joint.lowerLimit || state.q[i] > joint.upperLimit) {
      const bool below = state.q[i] < joint.lowerLimit;
      throw std::invalid_argument(
          jointLabel("q", i, joint) + ": " + describe(state.q[i], joint, false) + " is " +
          (below ? "below its lower limit " : "above its upper limit ") +
          describe(below ? joint.lowerLimit : joint.upperLimit, joint, false));
    }
    if (std::abs(state.qd[i]) > joint.velocityLimit) {
      throw std::invalid_argument(jointLabel("qd", i, joint) + ": " +
                                  describe(state.qd[i], joint, true) + " exceeds its rate limit " +
                                  describe(joint.velocityLimit, joint, true));
    }
  }
  for (int k = 0; k < 3; ++k) {
    requireFinite(state.platform.velocity[k], "platform.velocity[" + std::to_string(k) + "]");
    requireFinite(state.platform.acceleration[k],
                  "platform.acceleration[" + std::to_string(k) + "]");
  }
  // Named as in the state file (slope_deg, heading_deg), where the user gives them.
  requireFinite(state.slope, "slope_deg");
  requireFinite(state.heading, "heading_deg");
  if (std::abs(state.slope) >= M_PI / 2) {
    throw std::invalid_argument("slope_deg: must lie strictly between -90° and 90°");
  }
  validateToolLoads(model, state);
}

}  // namespace tipover
