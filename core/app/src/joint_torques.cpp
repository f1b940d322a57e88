#include "tipover/app/joint_torques.hpp"

#include "tipover/app/margin_words.hpp"

namespace tipover {

std::vector<JointTorqueRow> jointTorqueRows(const Model& model, const Report& report) {
  std::vector<JointTorqueRow> rows;
  rows.reserve(report.jointTorque.size());
  for (std::size_t i = 0; i < report.jointTorque.size(); ++i) {
    const ArmJoint& joint = model.joints()[i];
    const std::string unit = joint.type == JointType::Revolute ? " N·m" : " N";
    JointTorqueRow row;
    row.joint = joint.name;
    row.torque = report.jointTorque[i];
    row.torqueText = marginNumber(row.torque) + unit;
    const bool limited = hasEffortLimit(joint);
    row.ratio = effortRatio(joint, row.torque);
    row.limitText = limited ? marginNumber(joint.effortLimit) + unit : "none";
    row.ratioText = limited ? marginNumber(100.0 * row.ratio) + " %" : "-";
    row.overLimit = limited && row.ratio > 1.0;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace tipover
