#include "tipover/app/report_content.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "tipover/app/margin_words.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {
namespace {

// "(x, y)" or "(x, y, z)"; += sidesteps a false -Wrestrict of GCC 12 on "(" + string.
std::string vectorText(const Eigen::VectorXd& v, int decimals) {
  std::string text = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) text += ", ";
    text += reportNumber(v[i], decimals);
  }
  return text + ")";
}

const char* bandWords(MarginBand band) {
  switch (band) {
    case MarginBand::Safe:
      return "safe (below TOM_2)";
    case MarginBand::TriggerBand:
      return "avoiding (TOM_2 to TOM_1)";
    case MarginBand::PastTom1:
      return "stop (above TOM_1)";
  }
  return "";
}

// Eqs. 30-31 (TOM), 34 (TOM_opt) and the ZMP's distance to each axis.
ReportTable axisTable(const Model& model, const Parameters& parameters, const Report& report) {
  ReportTable table{
      "Tip-over moment per axis (Eqs. 30-31; TOM_opt Eq. 34)",
      {"axis", "TOM (N·m)", "TOM_opt (N·m)", "ΔTOM (N·m)", "ZMP distance (m)", "reading"},
      {}};
  const std::vector<std::string>& contacts = model.contactNames();
  for (int i = 0; i < model.axisCount(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    std::string name = model.axisName(i);
    if (contacts.size() == model.polygon().size())
      name += " (" + contacts[k] + " to " + contacts[(k + 1) % contacts.size()] + ")";
    table.rows.push_back({name, reportNumber(report.tom[k]), reportNumber(report.tomOpt[k]),
                          reportNumber(report.deltaTom[k]), reportNumber(report.zmpDistance[k], 3),
                          bandWords(marginBand(report.tom[k], parameters.margins))});
  }
  return table;
}

ReportTable summaryTable(const Model& model, const Report& report) {
  ReportTable table{"Summary", {"quantity", "value"}, {}};
  table.rows = {
      {"TOM_max", reportNumber(report.tomMax) + " N·m on " + model.axisName(report.tomMaxAxis)},
      {"σ (Eq. 35)", reportNumber(report.sigma) + " N²·m²"},
      {"Algorithm 1", std::string(toString(report.status)) + ": " + toString(report.reason)},
      {"mass with payload", reportNumber(report.mass) + " kg"},
      {"COM (frame M)", vectorText(report.com, 3) + " m"},
      {"ZMP (frame M)", vectorText(report.zmp, 3) + " m"},
  };
  std::string forces;
  for (std::size_t i = 0; i < report.supportForces.size(); ++i)
    forces += (i ? ", " : "") + reportNumber(report.supportForces[i], 1);
  table.rows.push_back({"support forces", forces + " N"});
  return table;
}

ReportTable criteriaTable(const Model& model, const Report& report) {
  ReportTable table{"Criteria", {"criterion", "verdict"}, {}};
  for (const CriterionVerdict& verdict : criteriaVerdicts(model, report))
    table.rows.push_back({verdict.criterion, verdict.verdict});
  return table;
}

ReportTable marginsTable(const Model& model, const Parameters& parameters, const State& state,
                         std::string& headline) {
  const MarginOptions options;
  MarginWorkspace workspace = makeMarginWorkspace(model, options);
  const Margins& margins = computeMargins(model, parameters, state, options, workspace);
  headline = marginsHeadline(model, margins);
  ReportTable table{"Margins: how far each may change, all else held", {"quantity", "margin"}, {}};
  for (const MarginSentence& sentence : marginSentences(model, state, options, margins))
    table.rows.push_back({sentence.quantity, sentence.text});
  return table;
}

std::string listText(const std::vector<double>& values, int decimals) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + reportNumber(values[i], decimals);
  return text;
}

ReportTable parametersTable(const LoadedRobot& robot, const Parameters& p) {
  const MassProperties bare = massWithoutPayload(robot.model);
  const auto limits = [](const Vec3& low, const Vec3& high) {
    return vectorText(low, 2) + " to " + vectorText(high, 2);
  };
  ReportTable table{"Model and parameters", {"parameter", "value"}, {}};
  table.rows = {
      {"URDF", robot.urdfPath},
      {"profile", robot.profilePath.empty() ? "none" : robot.profilePath},
      {"drive", toString(robot.model.drive())},
      {"platform, arm root, tool links", robot.model.platformLink() + ", " +
                                             robot.model.armRootLink() + ", " +
                                             robot.model.toolLink()},
      {"mass and COM without payload",
       reportNumber(bare.mass) + " kg at " + vectorText(bare.com, 3) + " m"},
      {"TOM_2 (avoidance starts)", reportNumber(p.margins.tom2) + " N·m"},
      {"TOM_1 (stop)", reportNumber(p.margins.tom1) + " N·m"},
      {"joint gains k_i (Eq. 36)", listText(p.jointGains, 3)},
      {"platform gains k_m (Eq. 36)", vectorText(p.platformGains, 3)},
      {"platform velocity limits", limits(p.platformVelocityMin, p.platformVelocityMax)},
      {"rolling friction, traction coefficient",
       reportNumber(p.terrain.rollingFriction, 3) + ", " +
           reportNumber(p.terrain.tractionCoefficient, 3)},
      {"scheme, period", std::to_string(static_cast<int>(p.scheme)) + ", " +
                             reportNumber(p.period * 1000.0, 3) + " ms"},
  };
  return table;
}

// Revolute joints in degrees, prismatic in metres; τ from Eq. 28.
ReportTable jointsTable(const Model& model, const State& state, const Report& report) {
  ReportTable table{
      "Arm joints", {"joint", "position", "rate", "acceleration", "limits", "torque or force"}, {}};
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    const bool revolute = joint.type == JointType::Revolute;
    const double scale = revolute ? degrees(1.0) : 1.0;
    const std::string unit = revolute ? "°" : " m";
    table.rows.push_back({joint.name, reportNumber(state.q[i] * scale) + unit,
                          reportNumber(state.qd[i] * scale) + unit + "/s",
                          reportNumber(state.qdd[i] * scale) + unit + "/s²",
                          reportNumber(joint.lowerLimit * scale, 1) + " to " +
                              reportNumber(joint.upperLimit * scale, 1) + unit,
                          reportNumber(report.jointTorque[static_cast<std::size_t>(i)]) +
                              (revolute ? " N·m" : " N")});
  }
  return table;
}

ReportTable stateTable(const State& state) {
  const Vec6& w = state.toolWrench;
  ReportTable table{"State", {"quantity", "value"}, {}};
  table.rows = {
      {"platform velocity v_x, v_y, ω_z",
       vectorText(state.platform.velocity, 3) + " m/s, m/s, rad/s"},
      {"platform acceleration", vectorText(state.platform.acceleration, 3) + " m/s², m/s², rad/s²"},
      {"slope, heading",
       reportNumber(degrees(state.slope)) + "°, " + reportNumber(degrees(state.heading)) + "°"},
      {"payload", reportNumber(state.payload.mass) + " kg at " + vectorText(state.payload.com, 3) +
                      " m (tool frame)"},
      {"tool force, moment",
       vectorText(w.head<3>(), 1) + " N, " + vectorText(w.tail<3>(), 1) + " N·m (tool frame)"},
  };
  return table;
}

}  // namespace

std::string reportNumber(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  // "-0.00" is shown as "0.00".
  const bool negativeZero = text[0] == '-' && std::strtod(text, nullptr) == 0.0;
  return negativeZero ? std::string(text + 1) : std::string(text);
}

ReportContent reportContent(const LoadedRobot& robot, const Parameters& parameters,
                            const State& state, const Report& report, const ReportSource& source) {
  const Model& model = robot.model;
  ReportContent content;
  content.title = "Tip-over report: " + model.name();
  content.facts = {
      "Robot: " + model.name() + " (" + std::filesystem::path(robot.urdfPath).filename().string() +
          ")",
      "State: " + source.state,
      "Tipover Studio " + source.version + ", " + source.date,
  };
  content.tables.push_back(axisTable(model, parameters, report));
  content.tables.push_back(summaryTable(model, report));
  content.tables.push_back(criteriaTable(model, report));
  content.tables.push_back(marginsTable(model, parameters, state, content.headline));
  content.tables.push_back(jointsTable(model, state, report));
  content.tables.push_back(stateTable(state));
  content.tables.push_back(parametersTable(robot, parameters));
  return content;
}

}  // namespace tipover
