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

// Only the joints on the tool's path move it; a mimic there moves it with its leader.
void toolPositionJacobian(const Model& model, const Workspace& ws, PositionJacobian& jacobian) {
  const Vec3& tool = ws.toolPose.translation;
  jacobian.setZero();
  for (const int k : model.toolPath()) {
    const Model::AxisAlignedJoint& aligned = model.axisAlignedJoints()[static_cast<std::size_t>(k)];
    const Pose& link = ws.linkPose[static_cast<std::size_t>(k + 1)];
    const Vec3 axis = link.rotation * aligned.axisFrameInLink.col(2);
    const Vec3 column =
        aligned.type == JointType::Revolute ? Vec3(axis.cross(tool - link.translation)) : axis;
    jacobian.col(aligned.stateJoint) += aligned.multiplier * column;
  }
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
