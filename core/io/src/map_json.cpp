#include "tipover/io/map_json.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "tipover/io/csv.hpp"

namespace tipover {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kCellMarginNames[kCellMarginCount] = {
    "payload_mass_kg",           "tool_force_n",
    "acceleration_forward_m_s2", "acceleration_backward_m_s2",
    "acceleration_left_m_s2",    "acceleration_right_m_s2",
    "yaw_rate_left_rad_s",       "yaw_rate_right_rad_s",
    "slope_at_heading_deg",      "worst_slope_deg"};
constexpr const char* kThresholdNames[kMarginThresholdCount] = {"avoidance", "stop", "tipping"};

// A column of one number per cell.
template <typename Value>
CsvColumn numbers(const std::string& name, const SweepResult& result, Value value) {
  CsvColumn column{name, {}, {}};
  for (Eigen::Index c = 0; c < result.count; ++c) column.numbers.push_back(value(c));
  return column;
}

// A column of one word per cell.
template <typename Value>
CsvColumn words(const std::string& name, const SweepResult& result, Value value) {
  CsvColumn column{name, {}, {}};
  for (Eigen::Index c = 0; c < result.count; ++c) column.text.push_back(value(c));
  return column;
}

void addAxes(std::vector<CsvColumn>& columns, const MapLayout& layout, const SweepResult& result) {
  long stride = 1;
  for (std::size_t a = 0; a < layout.axes.size(); ++a) {
    const MapAxisLayout& axis = layout.axes[a];
    const long size = static_cast<long>(axis.values.size());
    const auto index = [&, stride](Eigen::Index c) { return (result.first + c) / stride % size; };
    columns.push_back(numbers(a == 0 ? "i" : "j", result, [&, index](Eigen::Index c) {
      return static_cast<double>(index(c));
    }));
    columns.push_back(numbers(axis.column, result, [&, index](Eigen::Index c) {
      return axis.values[static_cast<std::size_t>(index(c))];
    }));
    stride *= size;
  }
}

void addMargins(std::vector<CsvColumn>& columns, const SweepResult& result) {
  for (int m = 0; m < kCellMarginCount; ++m) {
    const double scale = m >= 8 ? 1.0 / kDegree : 1.0;  // the slopes in degrees
    for (int t = 0; t < kMarginThresholdCount; ++t) {
      const int row = kMarginThresholdCount * m + t;
      const std::string name = std::string(kCellMarginNames[m]) + "_" + kThresholdNames[t];
      columns.push_back(words(name, result, [&](Eigen::Index c) {
        const auto status = static_cast<MarginStatus>(result.marginStatus(row, c));
        return status == MarginStatus::Bounded ? shortestNumber(result.marginChange(row, c) * scale)
                                               : std::string(toString(status));
      }));
    }
  }
}

}  // namespace

long MapLayout::cells() const {
  long cells = axes.empty() ? 0 : 1;
  for (const MapAxisLayout& axis : axes) cells *= static_cast<long>(axis.values.size());
  return cells;
}

std::string mapCsv(const MapLayout& layout, const SweepResult& result) {
  const auto reached = [&](Eigen::Index c) {
    return result.reached[static_cast<std::size_t>(c)] != 0;
  };
  const auto at = [](const auto& values, Eigen::Index c) {
    return values[static_cast<std::size_t>(c)];
  };
  std::vector<CsvColumn> columns;
  columns.push_back(numbers("cell", result,
                            [&](Eigen::Index c) { return static_cast<double>(result.first + c); }));
  addAxes(columns, layout, result);
  columns.push_back(
      numbers("reached", result, [&](Eigen::Index c) { return reached(c) ? 1.0 : 0.0; }));
  columns.push_back(
      numbers("tom_max", result, [&](Eigen::Index c) { return at(result.tomMax, c); }));
  columns.push_back(words("tom_max_axis", result, [&](Eigen::Index c) {
    return reached(c) ? layout.axisNames[static_cast<std::size_t>(at(result.tomMaxAxis, c))]
                      : std::string();
  }));
  columns.push_back(words("status", result, [&](Eigen::Index c) {
    return reached(c) ? std::string(toString(at(result.status, c))) : std::string();
  }));
  columns.push_back(numbers("sigma", result, [&](Eigen::Index c) { return at(result.sigma, c); }));
  columns.push_back(numbers("torque_ratio_max", result,
                            [&](Eigen::Index c) { return at(result.torqueRatio, c); }));
  columns.push_back(words("torque_ratio_joint", result, [&](Eigen::Index c) {
    const int joint = at(result.torqueJoint, c);
    return joint >= 0 ? layout.jointNames[static_cast<std::size_t>(joint)] : std::string();
  }));
  for (std::size_t i = 0; i < layout.jointNames.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    columns.push_back(numbers("torque_" + layout.jointNames[i], result,
                              [&, row](Eigen::Index c) { return result.torque(row, c); }));
  }
  for (std::size_t i = 0; layout.ik && i < layout.jointNames.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const bool revolute = layout.jointRevolute[i];
    columns.push_back(numbers("q_" + layout.jointNames[i] + (revolute ? "_deg" : "_m"), result,
                              [&, row, revolute](Eigen::Index c) {
                                return reached(c) ? result.q(row, c) / (revolute ? kDegree : 1.0)
                                                  : kNan;
                              }));
  }
  if (layout.margins) addMargins(columns, result);
  return csvText(columns);
}

}  // namespace tipover
