#include "tipover/app/drag.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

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
                         const Vec3& target, double damping, DragWorkspace& ws) {
  const Vec3 point = dragPoint(model, state, body, pointInLink, ws);
  // Column of joint k on the path: z_k × (p − o_k) for a revolute joint, z_k for a prismatic
  // one (the geometric Jacobian over Eqs. 2–6's poses), summed into its state joint.
  ws.jacobian.setZero();
  for (int k = body - 1; k >= 0; k = model.parent(k)) {
    const Model::AxisAlignedJoint& aligned = model.axisAlignedJoints()[static_cast<std::size_t>(k)];
    const Pose& link = ws.poses.linkPose[static_cast<std::size_t>(k + 1)];
    const Vec3 axis = link.rotation * aligned.axisFrameInLink.col(2);
    const Vec3 column =
        aligned.type == JointType::Revolute ? Vec3(axis.cross(point - link.translation)) : axis;
    ws.jacobian.col(aligned.stateJoint) += aligned.multiplier * column;
  }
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
