#include "tipover/core/position_ik.hpp"

#include <algorithm>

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
    toolPositionJacobian(model, ws.evaluation, ws.jacobian);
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

}  // namespace tipover
