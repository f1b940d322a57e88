// Dragging a link in the 3D view: one damped-least-squares step of the joints between the
// platform and the grabbed link that moves the grabbed point towards the mouse (as MuJoCo's
// perturbation or RViz's interactive markers feel), within the joint limits.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/rate_solver.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// Buffers of dragStep, sized once for a model.
struct DragWorkspace {
  explicit DragWorkspace(const Model& model);
  Workspace poses;
  RateSolver solver;
  PositionJacobian jacobian;
  Eigen::VectorXd preferred, lower, upper;
};

// The change of the state joints, dq, that moves the point `pointInLink` of workspace body
// `body` (1 … treeJointCount: the link of tree joint body − 1; its link frame) towards
// `target` (frame M): argmin |J dq − (target − p)|² + λ² |dq|² with λ = `damping` (m per rad),
// J the point's position Jacobian over the joints on the path from the arm root to the body
// (pointPositionJacobian: mimic joints through their leaders) that `ikJoints` allows
// (Parameters::ikJoints; empty: all), q + dq held within the joint limits. Any other joint
// gets 0. Throws std::invalid_argument for a body out of range.
[[nodiscard]] Eigen::VectorXd dragStep(const Model& model, const State& state, int body,
                                       const Vec3& pointInLink, const Vec3& target, double damping,
                                       const std::vector<bool>& ikJoints, DragWorkspace& ws);

// The grabbed point in frame M at the state: where the drag starts from, and the check of
// the step.
[[nodiscard]] Vec3 dragPoint(const Model& model, const State& state, int body,
                             const Vec3& pointInLink, DragWorkspace& ws);

}  // namespace tipover
