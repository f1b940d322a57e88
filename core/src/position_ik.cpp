#include "tipover/core/position_ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tipover/core/parameters.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {

PositionIkWorkspace::PositionIkWorkspace(const Model& model)
    : evaluation(makeWorkspace(model)),
      probe(makeState(model)),
      solver(model.jointCount()),
      jacobian(3, model.jointCount()) {
  for (Eigen::VectorXd* v : {&step, &preferred, &lower, &upper}) v->setZero(model.jointCount());
}

Vec3 toolPositionInR(const Model& model, const Eigen::VectorXd& q, PositionIkWorkspace& ws) {
  ws.probe.q = q;
  computeBodyPoses(model, ws.probe, ws.evaluation);
  return ws.evaluation.toolPose.translation - model.originR();
}

bool solvePositionIk(const Model& model, const Eigen::VectorXd& start, const Vec3& target,
                     const PositionIkOptions& options, PositionIkWorkspace& ws,
                     Eigen::VectorXd& q) {
  q = start;
  for (int iteration = 0; iteration <= options.maxIterations; ++iteration) {
    Vec3 error = target - toolPositionInR(model, q, ws);
    const double distance = error.norm();
    if (distance < options.tolerance) return true;
    if (iteration == options.maxIterations) break;
    if (distance > options.maxStep) error *= options.maxStep / distance;
    toolPositionJacobian(model, options.ikJoints, ws.evaluation, ws.jacobian);
    for (int i = 0; i < model.jointCount(); ++i) {
      const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
      ws.lower[i] = joint.lowerLimit - q[i];
      ws.upper[i] = joint.upperLimit - q[i];
    }
    if (distance > options.pullRadius) {
      ws.preferred = options.startPull * (start - q);
    } else {
      ws.preferred.setZero();
    }
    ws.solver.solve(ws.jacobian, error, options.damping, ws.preferred, ws.lower, ws.upper, ws.step);
    q += ws.step;
    for (int i = 0; i < model.jointCount(); ++i) {
      const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
      q[i] = std::clamp(q[i], joint.lowerLimit, joint.upperLimit);
    }
  }
  return false;
}

namespace {

// The tool moved vertically from where `start` has it to z = height, in steps of at most
// options.maxStep, each solved from the last.
bool stepToHeight(const Model& model, const Eigen::VectorXd& start, double height,
                  const PositionIkOptions& options, PositionIkWorkspace& ws, Eigen::VectorXd& q) {
  const Vec3 from = toolPositionInR(model, start, ws);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::abs(height - from.z()) / options.maxStep)));
  Eigen::VectorXd last = start;
  for (int k = 1; k <= steps; ++k) {
    const Vec3 target(from.x(), from.y(), from.z() + (height - from.z()) * k / steps);
    if (!solvePositionIk(model, last, target, options, ws, q)) return false;
    last = q;
  }
  return true;
}

}  // namespace

std::vector<int> toolIkJoints(const Model& model, const std::vector<bool>& ikJoints) {
  std::vector<bool> moves(static_cast<std::size_t>(model.jointCount()), false);
  for (const int k : model.toolPath()) {
    const int joint = model.axisAlignedJoints()[static_cast<std::size_t>(k)].stateJoint;
    if (ikMayMove(ikJoints, joint)) moves[static_cast<std::size_t>(joint)] = true;
  }
  std::vector<int> joints;
  for (int i = 0; i < model.jointCount(); ++i)
    if (moves[static_cast<std::size_t>(i)]) joints.push_back(i);
  return joints;
}

std::vector<Eigen::VectorXd> heightSeeds(const Model& model, const Eigen::VectorXd& start,
                                         const std::vector<bool>& ikJoints) {
  std::vector<int> allowed;
  for (int i = 0; i < model.jointCount(); ++i)
    if (ikMayMove(ikJoints, i)) allowed.push_back(i);
  std::vector<Eigen::VectorXd> seeds;
  if (allowed.size() < 2) return seeds;
  const auto range = [&](int i, double t) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    const double lower = std::isfinite(joint.lowerLimit) ? joint.lowerLimit : -std::numbers::pi;
    const double upper = std::isfinite(joint.upperLimit) ? joint.upperLimit : std::numbers::pi;
    return lower + (upper - lower) * t;
  };
  constexpr double fractions[] = {1.0 / 6.0, 0.5, 5.0 / 6.0};
  for (const double shoulder : fractions) {
    for (const double elbow : fractions) {
      Eigen::VectorXd seed = start;
      seed[allowed[1]] = range(allowed[1], shoulder);
      if (allowed.size() > 2) seed[allowed[2]] = range(allowed[2], elbow);
      seeds.push_back(seed);
      if (allowed.size() == 2) break;
    }
  }
  return seeds;
}

bool reachHeight(const Model& model, const Eigen::VectorXd& start, double height,
                 const PositionIkOptions& options, PositionIkWorkspace& ws, Eigen::VectorXd& q) {
  if (stepToHeight(model, start, height, options, ws, q)) return true;
  for (const Eigen::VectorXd& seed : heightSeeds(model, start, options.ikJoints))
    if (stepToHeight(model, seed, height, options, ws, q)) return true;
  return false;
}

}  // namespace tipover
