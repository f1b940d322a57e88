#include "model_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "tipover/app/robot.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {

namespace {

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << (value == 0.0 ? 0.0 : value);  // no "-0.000"
  return out.str();
}

// [x, y, z] with the components padded to one width, so that columns of vectors line up.
template <typename Derived>
std::string vector(const Eigen::MatrixBase<Derived>& v, int decimals) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const std::string component = fixed(v[i], decimals);
    const std::size_t width = static_cast<std::size_t>(decimals) + 3;  // "-0." and the decimals
    text += (i > 0 ? ", " : "") +
            std::string(width > component.size() ? width - component.size() : 0, ' ') + component;
  }
  return text + "]";
}

// A joint quantity in the units a person reads: degrees for a revolute joint, metres for a
// prismatic one; "none" when unbounded. The unit is appended as given ("°", " m").
std::string jointQuantity(double value, JointType type, const char* revoluteUnit,
                          const char* prismaticUnit) {
  if (!std::isfinite(value)) return "none";
  if (type == JointType::Revolute) return fixed(degrees(value), 2) + revoluteUnit;
  return fixed(value, 4) + prismaticUnit;
}

// Columns padded to their widest cell; `rightAligned[c]` for columns of numbers.
class Table {
 public:
  explicit Table(std::vector<bool> rightAligned) : rightAligned_(std::move(rightAligned)) {}

  void addRow(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

  [[nodiscard]] std::string render(const std::string& indent) const {
    std::vector<std::size_t> widths(rightAligned_.size(), 0);
    for (const auto& row : rows_) {
      for (std::size_t c = 0; c < row.size(); ++c)
        widths[c] = std::max(widths[c], textWidth(row[c]));
    }
    std::string text;
    for (const auto& row : rows_) {
      std::string line = indent;
      for (std::size_t c = 0; c < row.size(); ++c) {
        const std::string padding(widths[c] - textWidth(row[c]), ' ');
        line += (c > 0 ? "  " : "") + (rightAligned_[c] ? padding + row[c] : row[c] + padding);
      }
      line.erase(line.find_last_not_of(' ') + 1);
      text += line + "\n";
    }
    return text;
  }

 private:
  // Characters on screen: UTF-8 continuation bytes (of °, ·, ²) take no column.
  static std::size_t textWidth(const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
      return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
  }

  std::vector<bool> rightAligned_;
  std::vector<std::vector<std::string>> rows_;
};

// The state joints grouped by chain, and the mimic joints that follow them.
std::string jointTables(const Model& model) {
  std::string text;
  text += "\nArm joints (" + std::to_string(model.jointCount()) +
          ", in state order, grouped by chain)\n";
  Table joints({true, false, false, true, true, true, true});
  joints.addRow({"#", "name", "type", "lower", "upper", "velocity", "effort"});
  for (const JointChain& chain : jointChains(model)) {
    joints.addRow({"", "chain " + chain.name, "", "", "", "", ""});
    for (const int i : chain.joints) {
      const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
      const bool revolute = joint.type == JointType::Revolute;
      joints.addRow({std::to_string(i), joint.name, revolute ? "revolute" : "prismatic",
                     jointQuantity(joint.lowerLimit, joint.type, "°", " m"),
                     jointQuantity(joint.upperLimit, joint.type, "°", " m"),
                     jointQuantity(joint.velocityLimit, joint.type, "°/s", " m/s"),
                     std::isfinite(joint.effortLimit)
                         ? fixed(joint.effortLimit, 2) + (revolute ? " N·m" : " N")
                         : "none"});
    }
  }
  text += joints.render("  ");
  if (!model.mimics().empty()) {
    text += "\nMimic joints (" + std::to_string(model.mimics().size()) +
            ", q = multiplier · q_leader + offset)\n";
    Table mimics({false, false, true, true});
    mimics.addRow({"name", "follows", "multiplier", "offset"});
    for (const MimicJoint& mimic : model.mimics()) {
      const ArmJoint& leader = model.joints()[static_cast<std::size_t>(mimic.leader)];
      mimics.addRow({mimic.joint.name, leader.name, fixed(mimic.multiplier, 4),
                     jointQuantity(mimic.offset, mimic.joint.type, "°", " m")});
    }
    text += mimics.render("  ");
  }
  return text;
}

}  // namespace

std::string modelText(const LoadedRobot& robot, const MassProperties& unloaded) {
  const Model& model = robot.model;
  std::string text;

  Table summary({false, false});
  summary.addRow({"Robot", model.name()});
  summary.addRow({"URDF", robot.urdfPath});
  summary.addRow({"Profile", robot.profilePath.empty() ? "none" : robot.profilePath});
  summary.addRow({"Mass", fixed(unloaded.mass, 3) + " kg  (without payload)"});
  summary.addRow({"COM", vector(unloaded.com, 4) + " m  (frame M, q = 0, without payload)"});
  summary.addRow({"Platform link", model.platformLink()});
  summary.addRow({"Arm root link", model.armRootLink()});
  std::string tools;
  for (const Model::Tool& tool : model.tools()) tools += (tools.empty() ? "" : ", ") + tool.link;
  summary.addRow({model.toolCount() > 1 ? "Tool links" : "Tool link", tools});
  summary.addRow({"Drive", tipover::toString(model.drive())});
  summary.addRow({"Frame M", "xyz " + vector(model.platformToM().translation, 4) + " m, rpy " +
                                 vector(rollPitchYaw(model.platformToM().rotation), 4) +
                                 " rad  (in " + model.platformLink() + ")"});
  summary.addRow({"Frame R", "xyz " + vector(model.originR(), 4) + " m, rpy " +
                                 vector(Vec3::Zero().eval(), 4) + " rad  (in frame M)"});
  summary.addRow({"Default payload", fixed(model.defaultPayload().mass, 3) + " kg at " +
                                         vector(model.defaultPayload().com, 4) + " m  (in " +
                                         model.toolLink() + ")"});
  text += summary.render("");

  text += jointTables(model);

  text += "\nWheels (" + std::to_string(model.wheels().size()) + ")\n";
  Table wheels({false, true, false});
  wheels.addRow({"link", "radius", "contact (frame M)"});
  for (const Wheel& wheel : model.wheels()) {
    wheels.addRow({wheel.link, fixed(wheel.radius, 4) + " m", vector(wheel.contact, 4) + " m"});
  }
  text += wheels.render("  ");

  text += "\nSupport polygon (frame M, counterclockwise; axis i runs from vertex i to i + 1)\n";
  Table polygon({true, false, true, true, false});
  polygon.addRow({"#", "contact", "x", "y", "axis i"});
  for (std::size_t i = 0; i < model.polygon().size(); ++i) {
    polygon.addRow({std::to_string(i), model.contactName(static_cast<int>(i)),
                    fixed(model.polygon()[i].x(), 4) + " m",
                    fixed(model.polygon()[i].y(), 4) + " m", model.axisName(static_cast<int>(i))});
  }
  text += polygon.render("  ");

  text += "\nDetected\n";
  if (robot.detected.empty()) text += "  (nothing)\n";
  for (const std::string& sentence : robot.detected) text += "  - " + sentence + "\n";

  text += "\nWarnings\n";
  if (robot.warnings.empty()) text += "  (none)\n";
  for (const LoadWarning& warning : robot.warnings) {
    text += "  - " + warning.file + ": " + warning.element + ": " + warning.message + "\n";
  }
  return text;
}

}  // namespace tipover
