// The per-instant state of the robot: everything that changes from one evaluation to the
// next. Sizes follow the model's arm joints; make one with makeState(model). As a file:
// docs/state-format.md.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tipover/core/model.hpp"

namespace tipover {

// Motion of the platform in the ground plane: ξ = [v_x, v_y, ω_z] is the velocity of O_M
// and the yaw rate, components in frame M; `acceleration` is the time derivative of those
// three numbers (so the Coriolis term ω_z × v of Eq. 18 is not part of it).
struct PlatformMotion {
  Vec3 velocity = Vec3::Zero();      // m/s, m/s, rad/s
  Vec3 acceleration = Vec3::Zero();  // m/s², m/s², rad/s²
};

struct State {
  Eigen::VectorXd q;    // arm joint positions (rad or m), model joint order
  Eigen::VectorXd qd;   // joint rates
  Eigen::VectorXd qdd;  // joint accelerations
  PlatformMotion platform;
  double slope = 0.0;              // θ_m: pitch of the ground plane, rad (Eq. 1, W_S T)
  double heading = 0.0;            // φ_m: yaw of M in S, rad; 0 with a positive slope faces uphill
  Payload payload;                 // at the first tool (Model::toolLink)
  Vec6 toolWrench = Vec6::Zero();  // [f; n] the environment applies to the first tool, in the
                                   // tool link's frame, about its origin (Eq. 26)
  // The same at tools 1.. of Model::tools(), one entry each (sized by makeState).
  std::vector<Payload> otherPayloads;
  std::vector<Vec6> otherToolWrenches;
};

// The payload and the tool wrench at tool t of Model::tools() (0: payload, toolWrench).
[[nodiscard]] inline const Payload& payloadAt(const State& state, int t) {
  return t == 0 ? state.payload : state.otherPayloads[static_cast<std::size_t>(t - 1)];
}
[[nodiscard]] inline Payload& payloadAt(State& state, int t) {
  return t == 0 ? state.payload : state.otherPayloads[static_cast<std::size_t>(t - 1)];
}
[[nodiscard]] inline const Vec6& toolWrenchAt(const State& state, int t) {
  return t == 0 ? state.toolWrench : state.otherToolWrenches[static_cast<std::size_t>(t - 1)];
}
[[nodiscard]] inline Vec6& toolWrenchAt(State& state, int t) {
  return t == 0 ? state.toolWrench : state.otherToolWrenches[static_cast<std::size_t>(t - 1)];
}

// A state at rest on flat ground at q = 0 (clamped into the limits) with the default payload.
[[nodiscard]] State makeState(const Model& model);

// Throws std::invalid_argument naming the first offending value: wrong sizes, a value that
// is not finite, a joint outside its limits, a negative payload mass, not one payload and tool
// wrench per tool.
void validateState(const Model& model, const State& state);

}  // namespace tipover
