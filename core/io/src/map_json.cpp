#include "tipover/io/map_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace tipover {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr const char* kCellMarginNames[kCellMarginCount] = {
    "payload_mass_kg",           "tool_force_n",
    "acceleration_forward_m_s2", "acceleration_backward_m_s2",
    "acceleration_left_m_s2",    "acceleration_right_m_s2",
    "yaw_rate_left_rad_s",       "yaw_rate_right_rad_s",
    "slope_at_heading_deg",      "worst_slope_deg"};
constexpr const char* kThresholdNames[kMarginThresholdCount] = {"avoidance", "stop", "tipping"};

// A number as the CSV writes it; NaN (no value) as an empty field.
void add(std::string& csv, double value) {
  csv += ',';
  if (!std::isnan(value)) csv += shortestNumber(value);
}

void addHeader(std::string& csv, const MapLayout& layout) {
  csv += "cell";
  for (std::size_t a = 0; a < layout.axes.size(); ++a)
    csv += std::string(a == 0 ? ",i," : ",j,") + layout.axes[a].column;
  csv += ",reached,tom_max,tom_max_axis,status,sigma,torque_ratio_max,torque_ratio_joint";
  for (const std::string& joint : layout.jointNames) csv += ",torque_" + joint;
  if (layout.ik) {
    for (std::size_t i = 0; i < layout.jointNames.size(); ++i)
      csv += ",q_" + layout.jointNames[i] + (layout.jointRevolute[i] ? "_deg" : "_m");
  }
  if (layout.margins) {
    for (const char* margin : kCellMarginNames)
      for (const char* threshold : kThresholdNames)
        csv += std::string(",") + margin + "_" + threshold;
  }
  csv += '\n';
}

void addMargins(std::string& csv, const SweepResult& result, Eigen::Index c) {
  for (int m = 0; m < kCellMarginCount; ++m) {
    const double scale = m >= 8 ? 1.0 / kDegree : 1.0;  // the slopes in degrees
    for (int t = 0; t < kMarginThresholdCount; ++t) {
      const int row = kMarginThresholdCount * m + t;
      const auto status = static_cast<MarginStatus>(result.marginStatus(row, c));
      if (status == MarginStatus::Bounded) {
        add(csv, result.marginChange(row, c) * scale);
      } else {
        csv += std::string(",") + toString(status);
      }
    }
  }
}

void addRow(std::string& csv, const MapLayout& layout, const SweepResult& result, Eigen::Index c) {
  const auto s = static_cast<std::size_t>(c);
  const long cell = result.first + c;
  csv += std::to_string(cell);
  long rest = cell;
  for (const MapAxisLayout& axis : layout.axes) {
    const long size = static_cast<long>(axis.values.size());
    csv += ',' + std::to_string(rest % size);
    add(csv, axis.values[static_cast<std::size_t>(rest % size)]);
    rest /= size;
  }
  const bool reached = result.reached[s] != 0;
  csv += reached ? ",1" : ",0";
  add(csv, result.tomMax[s]);
  csv += ',';
  if (reached) csv += layout.axisNames[static_cast<std::size_t>(result.tomMaxAxis[s])];
  csv += ',';
  if (reached) csv += toString(result.status[s]);
  add(csv, result.sigma[s]);
  add(csv, result.torqueRatio[s]);
  csv += ',';
  if (result.torqueJoint[s] >= 0)
    csv += layout.jointNames[static_cast<std::size_t>(result.torqueJoint[s])];
  for (Eigen::Index i = 0; i < result.torque.rows(); ++i) add(csv, result.torque(i, c));
  if (layout.ik) {
    for (Eigen::Index i = 0; i < result.q.rows(); ++i) {
      const double scale = layout.jointRevolute[static_cast<std::size_t>(i)] ? 1.0 / kDegree : 1.0;
      add(csv, reached ? result.q(i, c) * scale : std::nan(""));
    }
  }
  if (layout.margins) addMargins(csv, result, c);
  csv += '\n';
}

}  // namespace

long MapLayout::cells() const {
  long cells = axes.empty() ? 0 : 1;
  for (const MapAxisLayout& axis : axes) cells *= static_cast<long>(axis.values.size());
  return cells;
}

std::string mapCsv(const MapLayout& layout, const SweepResult& result) {
  std::string csv;
  addHeader(csv, layout);
  for (Eigen::Index c = 0; c < result.count; ++c) addRow(csv, layout, result, c);
  return csv;
}

}  // namespace tipover
