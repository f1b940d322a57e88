// The one table of definitions behind every number's tooltip (TOM bars, axes and criteria
// tables, the avoidance panel, the margins panel): what the number is and where the paper
// (Ding et al., IEEE Access 2019) defines it, or that it is not the paper's.
#pragma once

#include <string>
#include <string_view>

namespace tipover {

enum class Term {
  Axis,
  Tom,
  TomOpt,
  DeltaTom,
  SupportForce,
  AxisState,
  Tom1,
  Tom2,
  TomMax,
  Sigma,
  SqrtSigma,
  ZmpMargin,
  ForceAngle,
  MomentHeight,
  MinSupportForce,
  Traction,
  AvoidanceStatus,
  AvoidanceAction,
  AvoidanceReason,
  JointRate,
  PlatformVelocity,
  MarginPayload,
  MarginToolForce,
  MarginAcceleration,
  MarginBraking,
  MarginLateral,
  MarginYawRate,
  MarginTurningRadius,
  MarginSlope,
  MarginWorstHeading,
  Count
};

struct Definition {
  std::string_view symbol;    // "TOM_i,i+1"
  std::string_view meaning;   // one or two plain sentences
  std::string_view equation;  // "Eqs. 30–31", "Algorithm 1", or "not in the paper: …"
};

[[nodiscard]] const Definition& definition(Term term);

// "TOM_i,i+1 — tip-over moment about … (paper: Eqs. 30–31)", the tooltip's text.
[[nodiscard]] std::string definitionText(Term term);

}  // namespace tipover
