// The criteria table's rows: the numbers formatted, the verdicts as the app layer decides
// them (tipover/app/verdicts.hpp; the CriteriaModel shows the rows).
#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "tipover/app/verdicts.hpp"
#include "tipover/widgets/report_models.hpp"

namespace tipover::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("CriteriaModel", text); }

QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }

// A value with its unit ("%1 m"), or "undefined" where the core has none (a NaN ZMP margin
// when the ground carries no normal load).
QString measure(const QString& format, double value, int decimals) {
  return std::isfinite(value) ? format.arg(number(value, decimals)) : tr("undefined");
}

Tone toneOf(VerdictLevel level) {
  switch (level) {
    case VerdictLevel::Good:
      return Tone::Good;
    case VerdictLevel::Caution:
      return Tone::Warn;
    case VerdictLevel::Bad:
      return Tone::Bad;
    case VerdictLevel::Undefined:
      break;
  }
  return Tone::Neutral;
}

}  // namespace

std::vector<CriterionRow> criteriaRows(const Model& model, const Report& r) {
  const auto minForce = std::min_element(r.supportForces.begin(), r.supportForces.end());
  // In the app layer's order: TOM_max, ZMP, force-angle, moment-height, support forces, traction.
  const std::vector<CriterionVerdict> verdicts = criteriaVerdicts(model, r);
  const auto verdict = [&verdicts](std::size_t i) {
    return QString::fromStdString(verdicts[i].verdict);
  };
  const auto tone = [&verdicts](std::size_t i) { return toneOf(verdicts[i].level); };
  return {
      {tr("TOM_max (ITOMSC)"),
       tr("%1 N·m on %2")
           .arg(number(r.tomMax, 1), QString::fromStdString(model.axisName(r.tomMaxAxis))),
       verdict(0),
       definitionTip(Term::TomMax) +
           tr("\nAlgorithm 1's status: %1.").arg(QString::fromUtf8(toString(r.reason))),
       tone(0)},
      {tr("√σ (TOM transfer)"), tr("%1 N·m").arg(number(std::sqrt(r.sigma), 1)),
       tr("0 when balanced"), definitionTip(Term::SqrtSigma), Tone::Neutral},
      {tr("ZMP margin"), measure(tr("%1 m"), r.zmpMargin, 3), verdict(1),
       definitionTip(Term::ZmpMargin), tone(1)},
      {tr("Force-angle β"), measure(tr("%1 N·rad"), r.forceAngleMeasure, 1), verdict(2),
       definitionTip(Term::ForceAngle), tone(2)},
      {tr("Moment-height α"), measure(tr("%1 kg·m²·N·m"), r.momentHeightMeasure, 1), verdict(3),
       definitionTip(Term::MomentHeight), tone(3)},
      {tr("Support forces (min)"),
       minForce == r.supportForces.end() ? QString("–") : tr("%1 N").arg(number(*minForce, 1)),
       verdict(4), definitionTip(Term::MinSupportForce), tone(4)},
      {tr("Traction"),
       tr("%1 N of %2 N normal")
           .arg(number(std::hypot(r.tractionForce.x(), r.tractionForce.y()), 1),
                number(r.normalForce, 1)),
       verdict(5), definitionTip(Term::Traction), tone(5)},
  };
}

}  // namespace tipover::studio
