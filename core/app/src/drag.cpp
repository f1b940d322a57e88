#include "tipover/app/drag.hpp"

#include <stdexcept>
#include <string>

#include "tipover/core/simulate.hpp"

namespace tipover {

DragWorkspace::DragWorkspace(const Model& model)
    : poses(makeWorkspace(model)),
      solver(model.jointCount()),
      jacobian(3, model.jointCount()),
      preferred(Eigen::VectorXd::Zero(model.jointCount())),
      lower(model.jointCount()),
      upper(model.jointCount()) {}

Vec3 dragPoint(const Model& model, const State& state, int body, const Vec3& pointInLink,
               DragWorkspace& ws) {
  if (body < 1 || body > model.treeJointCount())
    throw std::invalid_argument("drag: body " + std::to_string(body) + " is not an arm link");
  computeBodyPoses(model, state, ws.poses);
  const Pose& link = ws.poses.linkPose[static_cast<std::size_t>(body)];
  return link.rotation * pointInLink + link.translation;
}

Eigen::VectorXd dragStep(const Model& model, const State& state, int body, const Vec3& pointInLink,
                         const Vec3& target, double damping, const std::vector<bool>& ikJoints,
                         DragWorkspace& ws) {
  const Vec3 point = dragPoint(model, state, body, pointInLink, ws);
  pointPositionJacobian(model, ikJoints, ws.poses, body, point, ws.jacobian);
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    ws.lower[i] = joint.lowerLimit - state.q[i];
    ws.upper[i] = joint.upperLimit - state.q[i];
  }
  Eigen::VectorXd dq(model.jointCount());
  ws.solver.solve(ws.jacobian, target - point, damping, ws.preferred, ws.lower, ws.upper, dq);
  return dq;
}

}  // namespace tipover
