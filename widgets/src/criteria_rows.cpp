// The criteria's verdicts, decided in one function (the CriteriaModel shows its rows).
#include "tipover/widgets/report_models.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace tipover::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("CriteriaModel", text); }

QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }

Tone sign(bool good) { return good ? Tone::Good : Tone::Bad; }

}  // namespace

std::vector<CriterionRow> criteriaRows(const Model& model, const Report& r) {
  const auto minForce = std::min_element(r.supportForces.begin(), r.supportForces.end());
  const int lifting = static_cast<int>(std::count_if(r.supportForces.begin(), r.supportForces.end(), [](double f) { return f < 0; }));
  const auto& platformInertia = model.platformInertiaAboutAxes();
  const bool vehicleHasInertia = std::any_of(platformInertia.begin(), platformInertia.end(), [](double i) { return i > 0; });
  return {
      {tr("TOM_max (ITOMSC)"), tr("%1 N·m on %2").arg(number(r.tomMax, 1), QString::fromStdString(model.axisName(r.tomMaxAxis))),
       QString::fromUtf8(toString(r.status)),
       tr("Largest tip-over moment over the axes (Eqs. 30–31) and Algorithm 1's status: %1.").arg(QString::fromUtf8(toString(r.reason))),
       statusTone(r.status)},
      {tr("√σ (TOM transfer)"), tr("%1 N·m").arg(number(std::sqrt(r.sigma), 1)), tr("0 when balanced"),
       tr("Square root of σ = ½ Σ ΔTOM_i² (Eq. 35): how far the loads are shifted from the balanced configuration."),
       Tone::Neutral},
      {tr("ZMP margin"), tr("%1 m").arg(number(r.zmpMargin, 3)),
       r.zmpMargin > 0 ? tr("inside the polygon") : tr("outside: tipping"),
       tr("Smallest distance of the zero moment point from an axis, positive inside the support polygon."),
       sign(r.zmpMargin > 0)},
      {tr("Force-angle β"), tr("%1 N·rad").arg(number(r.forceAngleMeasure, 1)),
       r.forceAngleMeasure > 0 ? tr("stable") : tr("unstable"),
       tr("Papadopoulos–Rey force-angle measure: smallest angle between the net force and an axis's lever, times |f|."),
       sign(r.forceAngleMeasure > 0)},
      {tr("Moment-height α"), tr("%1 kg·m²·N·m").arg(number(r.momentHeightMeasure, 1)),
       !vehicleHasInertia          ? tr("undefined: massless platform")
       : r.momentHeightMeasure > 0 ? tr("stable")
                                   : tr("unstable"),
       tr("Moosavian–Alipour moment-height measure: restoring moment about each axis weighted by the vehicle's inertia about it."),
       !vehicleHasInertia ? Tone::Neutral : sign(r.momentHeightMeasure > 0)},
      {tr("Support forces (min)"),
       minForce == r.supportForces.end() ? QString("–") : tr("%1 N").arg(number(*minForce, 1)),
       lifting == 0 ? tr("all loaded") : tr("%1 lift(s)").arg(lifting),
       tr("Smallest normal force at a contact (least-norm distribution: a rigid chassis on equal springs)."),
       sign(lifting == 0)},
      {tr("Traction"),
       tr("%1 N of %2 N normal").arg(number(std::hypot(r.tractionForce.x(), r.tractionForce.y()), 1), number(r.normalForce, 1)),
       r.tractionOk ? tr("enough grip") : tr("lacking: stop"),
       tr("In-plane force the wheels must transmit against what the ground's adhesion supplies (Algorithm 1, step 3)."),
       sign(r.tractionOk)},
  };
}

}  // namespace tipover::studio
