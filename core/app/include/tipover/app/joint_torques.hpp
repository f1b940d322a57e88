// The joint torques of a report against the URDF's effort limits, in words and numbers, for
// the studio's joint-torque table.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"

namespace tipover {

struct JointTorqueRow {
  std::string joint;       // the state joint's name
  double torque = 0;       // Report::jointTorque, N·m (revolute) or N (prismatic)
  double ratio = 0;        // |torque| / effort limit; NaN when the URDF gives no finite limit
  std::string torqueText;  // "12.3 N·m"
  std::string limitText;   // "150 N·m", or "none"
  std::string ratioText;   // "8.2 %", or "-"
  bool overLimit = false;  // |torque| above the effort limit
};

// One row per state joint, in state order.
[[nodiscard]] std::vector<JointTorqueRow> jointTorqueRows(const Model& model, const Report& report);

}  // namespace tipover
