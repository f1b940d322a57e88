#include "model_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "tipover/app/model_summary.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {

namespace {

// A joint quantity in the units a person reads: degrees for a revolute joint, metres for a
// prismatic one; "none" when unbounded. The unit is appended as given ("°", " m").
std::string jointQuantity(double value, JointType type, const char* revoluteUnit,
                          const char* prismaticUnit) {
  if (!std::isfinite(value)) return "none";
  if (type == JointType::Revolute) return fixedText(degrees(value), 2) + revoluteUnit;
  return fixedText(value, 4) + prismaticUnit;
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
                         ? fixedText(joint.effortLimit, 2) + (revolute ? " N·m" : " N")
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
      mimics.addRow({mimic.joint.name, leader.name, fixedText(mimic.multiplier, 4),
                     jointQuantity(mimic.offset, mimic.joint.type, "°", " m")});
    }
    text += mimics.render("  ");
  }
  return text;
}

}  // namespace

std::string modelText(const LoadedRobot& robot) {
  const Model& model = robot.model;
  std::string text;

  Table summary({false, false});
  for (const SummaryLine& line : modelSummary(robot).lines)
    summary.addRow({line.label, line.value});
  text += summary.render("");

  text += jointTables(model);

  text += "\nWheels (" + std::to_string(model.wheels().size()) + ")\n";
  Table wheels({false, true, false});
  wheels.addRow({"link", "radius", "contact (frame M)"});
  for (const Wheel& wheel : model.wheels()) {
    wheels.addRow(
        {wheel.link, fixedText(wheel.radius, 4) + " m", vectorText(wheel.contact, 4) + " m"});
  }
  text += wheels.render("  ");

  text += "\nSupport polygon (frame M, counterclockwise; axis i runs from vertex i to i + 1)\n";
  Table polygon({true, false, true, true, false});
  polygon.addRow({"#", "contact", "x", "y", "axis i"});
  for (std::size_t i = 0; i < model.polygon().size(); ++i) {
    polygon.addRow({std::to_string(i), model.contactName(static_cast<int>(i)),
                    fixedText(model.polygon()[i].x(), 4) + " m",
                    fixedText(model.polygon()[i].y(), 4) + " m",
                    model.axisName(static_cast<int>(i))});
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
