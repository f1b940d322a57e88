// Position inverse kinematics of the tool link's origin, for one target at a time (a map's
// tool axes): damped least squares iterated from a start configuration, the arm's redundancy
// resolved by a pull towards that start in the task's null space (until the tool is within
// pullRadius of the target), joints kept within their position limits. Deterministic: the answer
// depends only on the start and the target.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/rate_solver.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

struct PositionIkOptions {
  double tolerance = 1e-6;  // m: converged when |target − tool| is below it
  int maxIterations = 200;  // then the target counts as unreachable
  double damping = 0.01;    // λ of the damped least squares, m per rad
  double maxStep = 0.05;    // m: the largest move of the tool asked for in one iteration
  double startPull = 0.2;   // per iteration: how strongly the joints return towards the start
  // The pull stops within this distance of the target (m): with it, the damping would leave
  // a small offset; without it the last iterations converge to the tolerance.
  double pullRadius = 1e-3;
  // The state joints it may move (Parameters::ikJoints); empty: every joint on the tool's
  // path. The others keep the start's positions.
  std::vector<bool> ikJoints;
};

// The state joints the tool's IK moves: those on the path from the arm root to the tool (a
// mimic there through its leader) that `ikJoints` allows (empty: all), in state order.
[[nodiscard]] std::vector<int> toolIkJoints(const Model& model, const std::vector<bool>& ikJoints);

// Buffers of solvePositionIk, sized once for a model.
struct PositionIkWorkspace {
  explicit PositionIkWorkspace(const Model& model);
  Workspace evaluation;
  State probe;
  RateSolver solver;
  PositionJacobian jacobian;
  Eigen::VectorXd step, preferred, lower, upper;
};

// The tool link origin in frame R (origin O_R, axes parallel to M) at joint positions q.
[[nodiscard]] Vec3 toolPositionInR(const Model& model, const Eigen::VectorXd& q,
                                   PositionIkWorkspace& ws);

// Joint positions, from `start` (within the limits), that put the tool link's origin at
// `target` (frame R). Writes them to `q` and returns true when |target − tool| < tolerance;
// false (q the last iterate) when the target is out of reach within the limits.
bool solvePositionIk(const Model& model, const Eigen::VectorXd& start, const Vec3& target,
                     const PositionIkOptions& options, PositionIkWorkspace& ws, Eigen::VectorXd& q);

// Joint positions that put the tool link's origin at height z = `height` (frame R), x and y
// free: from `start`, then from each seed of heightSeeds in order, the tool is moved straight
// up or down from where that start has it, in steps of at most options.maxStep, each solved
// from the last (so the arm can fold on its way). Writes the first success to `q` and returns
// true; false when no start reaches the height. Deterministic; allocates (not for a hot path).
bool reachHeight(const Model& model, const Eigen::VectorXd& start, double height,
                 const PositionIkOptions& options, PositionIkWorkspace& ws, Eigen::VectorXd& q);

// The seeds reachHeight tries after its start: `start` with the second and third of the
// joints `ikJoints` allows (every state joint when empty: a serial arm's shoulder and elbow)
// each at 1/6, 1/2 and 5/6 of its position range (±π for an unlimited joint), the second
// joint slowest: elbow-up and elbow-down variants, 9 in all (3 for two joints, none for fewer).
[[nodiscard]] std::vector<Eigen::VectorXd> heightSeeds(const Model& model,
                                                       const Eigen::VectorXd& start,
                                                       const std::vector<bool>& ikJoints = {});

}  // namespace tipover
