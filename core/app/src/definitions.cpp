#include "tipover/app/definitions.hpp"

#include <array>
#include <cstddef>

namespace tipover {

namespace {

// One row per Term, in the enum's order (checked by test_definitions).
constexpr std::array<Definition, static_cast<std::size_t>(Term::Count)> kDefinitions{{
    {"TOA_i,i+1", "The tip-over axis from support polygon vertex i to vertex i + 1, along o_i,i+1.",
     "Eq. 31"},
    {"TOM_i,i+1",
     "Tip-over moment about the axis: the arm's wrench on the platform and the platform's own "
     "weight and d'Alembert force, projected on the axis. Negative is the margin left; positive "
     "means the robot tips.",
     "Eqs. 30–31 (loads from Eqs. 27–29, 32–33)"},
    {"TOM_opt", "The same normal load acting at the support polygon's centroid: the balanced part.",
     "Eq. 34"},
    {"ΔTOM_i,i+1", "TOM − TOM_opt: how far the load is shifted towards this axis.", "Eq. 34"},
    {"F_n", "Normal force at the axis's first contact (least-norm distribution); negative lifts.",
     "not in the paper (a rigid chassis on equal springs)"},
    {"state",
     "Algorithm 1's reading of the TOM: safe below TOM_2, avoiding in the band, stop "
     "past TOM_1.",
     "Algorithm 1, lines 6–7"},
    {"TOM_1", "The stop margin: past it the robot is stopped.", "Algorithm 1 (Table 1)"},
    {"TOM_2", "The trigger margin: past it the avoidance (Eq. 36) runs.", "Algorithm 1 (Table 1)"},
    {"TOM_max", "The largest tip-over moment over the axes; its axis is the critical one.",
     "Algorithm 1, line 5 (Eqs. 30–31)"},
    {"σ", "TOM transfer: σ = ½ Σ ΔTOM_i², how far the loads are from the balanced configuration.",
     "Eq. 35"},
    {"√σ", "Square root of σ (Eq. 35), in N·m like the TOMs; 0 when balanced.", "Eq. 35"},
    {"ZMP margin",
     "Smallest distance of the zero moment point from an axis, positive inside the polygon.",
     "not in the paper (ZMP, refs. [6], [7]; compared in Section III)"},
    {"β",
     "Force-angle measure: smallest angle between the net force and an axis's lever, "
     "times |f|.",
     "not in the paper (force-angle, ref. [14])"},
    {"α",
     "Moment-height measure: restoring moment about each axis weighted by the vehicle's "
     "inertia about it.",
     "not in the paper (moment-height, ref. [17])"},
    {"min F_n", "Smallest normal force at a contact (least-norm distribution).",
     "not in the paper"},
    {"traction", "In-plane force the wheels must transmit against what adhesion supplies.",
     "Algorithm 1, line 3"},
    {"status",
     "Algorithm 1's status: safe below TOM_2, avoiding between TOM_2 and TOM_1, stop "
     "past TOM_1 or without traction.",
     "Algorithm 1"},
    {"action", "What the avoidance asks for this control period.", "Algorithm 1, lines 9–11"},
    {"reason", "Why Algorithm 1 chose its status.", "Algorithm 1"},
    {"q̇_i, Δq̇_i", "A joint's rate and the avoidance's change to it, −k_i ∂σ/∂q_i.",
     "Eq. 36 (first row)"},
    {"ξ̇, Δξ̇", "The platform's velocity (v_x, v_y, ω_z) and its change −k_m ∂σ/∂ξ.",
     "Eq. 36 (second row)"},
    {"payload margin",
     "Extra payload mass the tool can carry before TOM_max reaches TOM_2, TOM_1 and 0 (the "
     "payload enters as the tool wrench).",
     "Eq. 26 into Eqs. 28, 30 (search: not in the paper)"},
    {"tool force margin",
     "Extra force at the tool, along the chosen direction, before each "
     "threshold.",
     "Eq. 26 into Eqs. 28, 30 (search: not in the paper)"},
    {"acceleration margin",
     "Forward platform acceleration before each threshold (its "
     "d'Alembert force m a_c on every body).",
     "Eqs. 33, 25 into Eq. 30 (search: not in the paper)"},
    {"braking margin", "Platform deceleration before each threshold.",
     "Eqs. 33, 25 into Eq. 30 (search: not in the paper)"},
    {"lateral margin", "Sideways platform acceleration before each threshold.",
     "Eqs. 33, 25 into Eq. 30 (search: not in the paper)"},
    {"yaw-rate margin", "Platform yaw rate before each threshold (the centripetal load).",
     "Eqs. 25, 33 into Eq. 30 (search: not in the paper)"},
    {"turning-radius margin",
     "Smallest turning radius at the present speed before each "
     "threshold.",
     "Eqs. 25, 33 into Eq. 30 (search: not in the paper)"},
    {"slope margin",
     "Ground slope at the present heading before each threshold (the weight's "
     "component G_M sin θ).",
     "Eqs. 1, 33 into Eq. 30 (search: not in the paper)"},
    {"worst heading", "The heading on which the smallest slope reaches each threshold.",
     "Eqs. 1, 33 into Eq. 30 (search: not in the paper)"},
}};

}  // namespace

const Definition& definition(Term term) { return kDefinitions[static_cast<std::size_t>(term)]; }

std::string definitionText(Term term) {
  const Definition& d = definition(term);
  std::string text;
  text.append(d.symbol).append(" — ").append(d.meaning).append(" (paper: ");
  text.append(d.equation).append(")");
  return text;
}

}  // namespace tipover
