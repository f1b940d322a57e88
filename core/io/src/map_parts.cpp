// The JSONL parts of a sharded map and their merge.
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "parts.hpp"
#include "tipover/io/map_json.hpp"

namespace tipover {
namespace {

using parts::Json;
constexpr const char* kKind = "tipover_map";

Json number(double value) { return std::isnan(value) ? Json(nullptr) : Json(value); }

Json layoutJson(const MapLayout& layout) {
  Json axes = Json::array();
  for (const MapAxisLayout& axis : layout.axes) {
    axes.push_back({{"parameter", axis.parameter},
                    {"joint", axis.joint},
                    {"unit", axis.unit},
                    {"label", axis.label},
                    {"column", axis.column},
                    {"values", axis.values},
                    {"base", axis.base}});
  }
  return {{"robot", layout.robot},
          {"axes", axes},
          {"axis_names", layout.axisNames},
          {"joint_names", layout.jointNames},
          {"joint_revolute", layout.jointRevolute},
          {"tom1", layout.tom1},
          {"tom2", layout.tom2},
          {"ik", layout.ik},
          {"margins", layout.margins}};
}

Json cellJson(const SweepResult& result, Eigen::Index c) {
  const auto s = static_cast<std::size_t>(c);
  const auto column = [&](const Eigen::MatrixXd& m) {
    Json values = Json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) values.push_back(number(m(r, c)));
    return values;
  };
  Json cell = {{"cell", result.first + c},
               {"reached", result.reached[s] != 0},
               {"tom_max", number(result.tomMax[s])},
               {"tom_max_axis", result.tomMaxAxis[s]},
               {"status", static_cast<int>(result.status[s])},
               {"sigma", number(result.sigma[s])},
               {"q", column(result.q)},
               {"torque", column(result.torque)},
               {"torque_ratio", number(result.torqueRatio[s])},
               {"torque_joint", result.torqueJoint[s]}};
  if (result.marginChange.rows() > 0) {
    cell["margin_change"] = column(result.marginChange);
    Json status = Json::array();
    for (Eigen::Index r = 0; r < result.marginStatus.rows(); ++r)
      status.push_back(result.marginStatus(r, c));
    cell["margin_status"] = status;
  }
  return cell;
}

// Reads one part; every complaint names the file, the line's key and the problem.
class PartReader {
 public:
  explicit PartReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(ErrorKind kind, const std::string& key, const std::string& problem) const {
    throw InputError(kind, file_, key, problem);
  }

  template <typename T>
  T get(const Json& object, const char* key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(ErrorKind::MissingKey, where + key, "missing");
    try {
      return it->get<T>();
    } catch (const nlohmann::json::exception&) {
      fail(ErrorKind::WrongType, where + key, "has the wrong type");
    }
  }

  // A whole number in [low, high]: a count, an index or a status, never a truncated float.
  int whole(const Json& object, const char* key, const std::string& where, int low = 0,
            int high = std::numeric_limits<int>::max()) const {
    const Json value = get<Json>(object, key, where);
    const bool integer = value.is_number_integer();
    const bool tooLarge =
        value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(high);
    const std::int64_t n = integer ? value.get<std::int64_t>() : 0;
    if (!integer || tooLarge || n < low || n > high)
      fail(ErrorKind::OutOfRange, where + key,
           "expected a whole number from " + std::to_string(low) + " to " + std::to_string(high) +
               ", got " + value.dump());
    return static_cast<int>(n);
  }

  double value(const Json& v) const {
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  }

  MapLayout layout(const Json& header) const {
    const Json json = get<Json>(header, "layout", "");
    MapLayout layout;
    layout.robot = get<std::string>(json, "robot", "layout.");
    for (const Json& axis : get<Json>(json, "axes", "layout.")) {
      MapAxisLayout a;
      a.parameter = get<std::string>(axis, "parameter", "layout.axes.");
      a.joint = get<std::string>(axis, "joint", "layout.axes.");
      a.unit = get<std::string>(axis, "unit", "layout.axes.");
      a.label = get<std::string>(axis, "label", "layout.axes.");
      a.column = get<std::string>(axis, "column", "layout.axes.");
      a.values = get<std::vector<double>>(axis, "values", "layout.axes.");
      a.base = get<double>(axis, "base", "layout.axes.");
      layout.axes.push_back(std::move(a));
    }
    layout.axisNames = get<std::vector<std::string>>(json, "axis_names", "layout.");
    layout.jointNames = get<std::vector<std::string>>(json, "joint_names", "layout.");
    layout.jointRevolute = get<std::vector<bool>>(json, "joint_revolute", "layout.");
    layout.tom1 = get<double>(json, "tom1", "layout.");
    layout.tom2 = get<double>(json, "tom2", "layout.");
    layout.ik = get<bool>(json, "ik", "layout.");
    layout.margins = get<bool>(json, "margins", "layout.");
    layout.fingerprint = get<std::string>(header, "fingerprint", "");
    if (layout.cells() != get<long>(header, "items", ""))
      fail(ErrorKind::Structure, "layout.axes",
           "the axes do not make the header's number of cells");
    return layout;
  }

  // One cell of `layout`: its axis and joint indices name one of the layout's.
  void cell(const Json& json, long expected, const MapLayout& layout, SweepResult& result,
            const std::string& where) const {
    if (get<long>(json, "cell", where) != expected)
      fail(ErrorKind::Structure, where + "cell", "expected cell " + std::to_string(expected));
    const Eigen::Index c = expected - result.first;
    const auto s = static_cast<std::size_t>(c);
    result.reached[s] = get<bool>(json, "reached", where) ? 1 : 0;
    result.tomMax[s] = value(get<Json>(json, "tom_max", where));
    result.tomMaxAxis[s] =
        whole(json, "tom_max_axis", where, 0, static_cast<int>(layout.axisNames.size()) - 1);
    result.status[s] = static_cast<TipOverStatus>(
        whole(json, "status", where, 0, static_cast<int>(TipOverStatus::Stop)));
    result.sigma[s] = value(get<Json>(json, "sigma", where));
    result.torqueRatio[s] = value(get<Json>(json, "torque_ratio", where));
    result.torqueJoint[s] =
        whole(json, "torque_joint", where, -1, static_cast<int>(layout.jointNames.size()) - 1);
    column(get<Json>(json, "q", where), result.q, c, where + "q");
    column(get<Json>(json, "torque", where), result.torque, c, where + "torque");
    if (result.marginChange.rows() == 0) return;
    column(get<Json>(json, "margin_change", where), result.marginChange, c,
           where + "margin_change");
    const Json status = get<Json>(json, "margin_status", where);
    if (!status.is_array() ||
        static_cast<Eigen::Index>(status.size()) != result.marginStatus.rows())
      fail(ErrorKind::WrongType, where + "margin_status", "has the wrong length");
    for (Eigen::Index r = 0; r < result.marginStatus.rows(); ++r)
      result.marginStatus(r, c) = status[static_cast<std::size_t>(r)].get<int>();
  }

 private:
  void column(const Json& values, Eigen::MatrixXd& m, Eigen::Index c,
              const std::string& key) const {
    if (!values.is_array() || static_cast<Eigen::Index>(values.size()) != m.rows())
      fail(ErrorKind::WrongType, key, "has the wrong length");
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      m(r, c) = value(values[static_cast<std::size_t>(r)]);
  }

  std::string file_;
};

}  // namespace

std::string mapPartJsonl(const MapLayout& layout, const Shard& shard, const SweepResult& result) {
  Json header = parts::headerJson(kKind, {layout.fingerprint, shard.index, shard.count,
                                          layout.cells(), result.first, result.count});
  header["layout"] = layoutJson(layout);
  std::string text = header.dump() + "\n";
  for (Eigen::Index c = 0; c < result.count; ++c) text += cellJson(result, c).dump() + "\n";
  return text;
}

MergedMap mergeMapParts(const std::vector<std::string>& texts,
                        const std::vector<std::string>& files) {
  std::vector<parts::Part> split;
  for (std::size_t p = 0; p < texts.size(); ++p)
    split.push_back(parts::split(texts[p], files[p], kKind));
  const std::vector<std::size_t> order = parts::order(split, files);
  MergedMap merged;
  merged.layout = PartReader(files[0]).layout(split[0].header);
  const long cells = merged.layout.cells();
  merged.result = makeSweepResult(static_cast<int>(merged.layout.jointNames.size()),
                                  merged.layout.margins, 0, cells);
  for (const std::size_t p : order) {
    const PartReader reader(files[p]);
    const parts::Header& h = split[p].fields;
    for (long k = 0; k < h.count; ++k) {
      const std::string where = "line " + std::to_string(k + 2) + ": ";
      const Json cell = parts::line(split[p].lines[static_cast<std::size_t>(k)], files[p], k + 2);
      reader.cell(cell, h.first + k, merged.layout, merged.result, where);
    }
  }
  return merged;
}

}  // namespace tipover
