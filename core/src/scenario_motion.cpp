// The scenario's motion in time and what a run recorded: the pieces of simulate.hpp that do
// not step the closed loop.
#include <Eigen/Geometry>

#include "tipover/core/rate_solver.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {

Vec3 PlatformProfile::velocity(double time) const {
  const VelocitySegment* current = nullptr;
  for (const VelocitySegment& segment : segments) {
    if (segment.start > time) break;
    current = &segment;
  }
  if (current == nullptr) return Vec3::Zero();
  return current->velocity + current->acceleration * (time - current->start);
}

void keepFirstSamples(SimulationHistory& h, int samples) {
  const auto count = static_cast<std::size_t>(samples);
  for (std::vector<double>* perSample : {&h.time, &h.heading, &h.tomMax, &h.sigma, &h.sqrtSigma})
    perSample->resize(count);
  h.status.resize(count);
  h.action.resize(count);
  for (Eigen::MatrixXd* matrix :
       {&h.q, &h.qd, &h.qdd, &h.tom, &h.deltaTom, &h.supportForces, &h.jointTorque})
    matrix->conservativeResize(Eigen::NoChange, samples);
  for (Eigen::Matrix3Xd* matrix :
       {&h.platformVelocity, &h.platformAcceleration, &h.toolPosition, &h.toolTarget})
    matrix->conservativeResize(Eigen::NoChange, samples);
}

Vec3 ToolPath::position(double time) const {
  return center + amplitude.cwiseProduct((angularFrequency * time + phase).array().sin().matrix());
}

// Walked from the body to the root, each joint's column added to its state joint's.
void pointPositionJacobian(const Model& model, const std::vector<bool>& ikJoints,
                           const Workspace& ws, int body, const Vec3& point,
                           PositionJacobian& jacobian) {
  jacobian.setZero();
  for (int k = body - 1; k >= 0; k = model.parent(k)) {
    const Model::AxisAlignedJoint& aligned = model.axisAlignedJoints()[static_cast<std::size_t>(k)];
    if (!ikMayMove(ikJoints, aligned.stateJoint)) continue;
    const Pose& link = ws.linkPose[static_cast<std::size_t>(k + 1)];
    const Vec3 axis = link.rotation * aligned.axisFrameInLink.col(2);
    const Vec3 column =
        aligned.type == JointType::Revolute ? Vec3(axis.cross(point - link.translation)) : axis;
    jacobian.col(aligned.stateJoint) += aligned.multiplier * column;
  }
}

void toolPositionJacobian(const Model& model, const std::vector<bool>& ikJoints,
                          const Workspace& ws, PositionJacobian& jacobian) {
  pointPositionJacobian(model, ikJoints, ws, model.toolBody() + 1, ws.toolPose.translation,
                        jacobian);
}

State recordedState(const Scenario& scenario, const SimulationHistory& history, int sample) {
  State state = scenario.initial;
  state.q = history.q.col(sample);
  state.qd = history.qd.col(sample);
  state.qdd = history.qdd.col(sample);
  state.platform.velocity = history.platformVelocity.col(sample);
  state.platform.acceleration = history.platformAcceleration.col(sample);
  state.heading = history.heading[static_cast<std::size_t>(sample)];
  return state;
}

}  // namespace tipover
