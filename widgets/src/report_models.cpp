#include "tipover/widgets/report_models.hpp"

#include <array>
#include <cmath>

#include "tipover/core/geometry.hpp"
#include "tipover/scene/scene.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }

}  // namespace

QColor toneColor(Tone tone) {
  switch (tone) {
    case Tone::Good:
      return {20, 130, 50};
    case Tone::Warn:
      return {190, 120, 0};
    case Tone::Bad:
      return {200, 30, 30};
    case Tone::Neutral:
      break;
  }
  return {60, 60, 70};
}

QString definitionTip(Term term) { return QString::fromStdString(definitionText(term)); }

Tone statusTone(TipOverStatus status) {
  switch (status) {
    case TipOverStatus::Safe:
      return Tone::Good;
    case TipOverStatus::Avoiding:
      return Tone::Warn;
    case TipOverStatus::Stop:
      return Tone::Bad;
  }
  return Tone::Neutral;
}

DocumentTableModel::DocumentTableModel(StudioDocument* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {}

void DocumentTableModel::replaceRows(int rows, const std::function<void()>& assign) {
  if (rows != rowCount()) {
    beginResetModel();
    assign();
    endResetModel();
    return;
  }
  assign();
  if (rows > 0) emit dataChanged(index(0, 0), index(rows - 1, columnCount() - 1));
}

// ---- AxesModel ----

AxesModel::AxesModel(StudioDocument* document, QObject* parent)
    : DocumentTableModel(document, parent) {
  connect(document_, &StudioDocument::evaluated, this, &AxesModel::onEvaluated);
  onEvaluated();
}

void AxesModel::onEvaluated() {
  const int rows = document_->hasRobot() ? static_cast<int>(document_->report().tom.size()) : 0;
  replaceRows(rows, [&] { rows_ = rows; });
}

int AxesModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : rows_; }

int AxesModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

double AxesModel::value(int axis, int column) const {
  const Report& report = document_->report();
  const auto i = static_cast<std::size_t>(axis);
  switch (column) {
    case Tom:
      return report.tom[i];
    case TomOpt:
      return report.tomOpt[i];
    case DeltaTom:
      return report.deltaTom[i];
    case SupportForce:
      return report.supportForces[i];
    case TomSafe:
    case TomTriggerBand:
    case TomPastTom1: {
      const AxisState state = marginBand(report.tom[i], document_->parameters().margins);
      return static_cast<int>(state) == column - TomSafe ? report.tom[i] : 0.0;
    }
    default:
      return 0.0;
  }
}

QVariant AxesModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rows_) return {};
  const int axis = index.row();
  const int column = index.column();
  const AxisState state = marginBand(document_->report().tom[static_cast<std::size_t>(axis)],
                                     document_->parameters().margins);
  if (column >= TomSafe)
    return role == Qt::DisplayRole || role == kValueRole ? QVariant(value(axis, column))
                                                         : QVariant();
  switch (role) {
    case Qt::DisplayRole:
      if (column == Axis) return QString::fromStdString(document_->model().axisName(axis));
      if (column == State)
        return headerData(TomSafe + static_cast<int>(state),
                          Qt::Horizontal);  // as the bars' legend
      return number(value(axis, column), column == SupportForce ? 0 : 1);
    case kValueRole:
      if (column == Axis || column == State) return {};
      return value(axis, column);
    case Qt::ToolTipRole:  // the column's definition; the state's reading in words as well
      return headerData(column, Qt::Horizontal, Qt::ToolTipRole).toString() +
             (column == State ? "\n" + QString::fromUtf8(toString(state)) : QString());
    case Qt::ForegroundRole:
      if (column != Tom && column != State) return {};
      return toneColor(
          std::array{Tone::Good, Tone::Warn, Tone::Bad}[static_cast<std::size_t>(state)]);
    case Qt::TextAlignmentRole:
      return column == Axis || column == State ? QVariant()
                                               : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    default:
      return {};
  }
}

QVariant AxesModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  static const std::array<const char*, ColumnCount> names{
      QT_TR_NOOP("axis"), QT_TR_NOOP("TOM (N·m)"), QT_TR_NOOP("TOM_opt"),
      QT_TR_NOOP("ΔTOM"), QT_TR_NOOP("F_n (N)"),   QT_TR_NOOP("state"),
      QT_TR_NOOP("safe"), QT_TR_NOOP("avoid"),     QT_TR_NOOP("stop")};
  static constexpr std::array<Term, State + 1> terms{
      Term::Axis, Term::Tom, Term::TomOpt, Term::DeltaTom, Term::SupportForce, Term::AxisState};
  if (role == Qt::DisplayRole) return tr(names[static_cast<std::size_t>(section)]);
  if (role == Qt::ToolTipRole && section <= State)
    return definitionTip(terms[static_cast<std::size_t>(section)]);
  return {};
}

// ---- CriteriaModel ----

CriteriaModel::CriteriaModel(StudioDocument* document, QObject* parent)
    : DocumentTableModel(document, parent) {
  connect(document_, &StudioDocument::evaluated, this, &CriteriaModel::onEvaluated);
  onEvaluated();
}

void CriteriaModel::onEvaluated() {
  if (!document_->hasRobot()) return;
  std::vector<CriterionRow> rows = criteriaRows(document_->model(), document_->report());
  replaceRows(static_cast<int>(rows.size()), [&] { rows_ = std::move(rows); });
}

int CriteriaModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int CriteriaModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : 3; }

QVariant CriteriaModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const CriterionRow& row = rows_[static_cast<std::size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
      return std::array{row.name, row.value, row.verdict}[static_cast<std::size_t>(index.column())];
    case Qt::ToolTipRole:
      return row.tip;
    case Qt::ForegroundRole:
      return index.column() == 2 ? QVariant(toneColor(row.tone)) : QVariant();
    default:
      return {};
  }
}

QVariant CriteriaModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return std::array{tr("criterion"), tr("value"), tr("verdict")}[static_cast<std::size_t>(section)];
}

// ---- SuggestionModel ----

SuggestionModel::SuggestionModel(StudioDocument* document, QObject* parent)
    : DocumentTableModel(document, parent) {
  connect(document_, &StudioDocument::evaluated, this, &SuggestionModel::onEvaluated);
  onEvaluated();
}

void SuggestionModel::onEvaluated() {
  if (!document_->hasRobot()) return;
  const Suggestion& s = document_->suggestion();
  const Model& model = document_->model();
  const State& state = document_->state();
  std::vector<Row> rows;
  rows.push_back({tr("σ (N²·m²)"), s.sigma, s.expectedSigma, 0, false, Term::Sigma});
  rows.push_back({tr("√σ (N·m)"), std::sqrt(s.sigma), std::sqrt(std::max(0.0, s.expectedSigma)), 2,
                  false, Term::SqrtSigma});
  rows.push_back({tr("TOM_max (N·m)"), s.tomMax, s.expectedTomMax, 2, false, Term::TomMax});
  for (int i = 0; i < model.jointCount(); ++i) {
    const bool revolute = model.joints()[static_cast<std::size_t>(i)].type == JointType::Revolute;
    const double scale = revolute ? degrees(1.0) : 1000.0;
    const QString unit = revolute ? QStringLiteral("°/s") : QStringLiteral("mm/s");
    const double delta = i < s.jointRates.size() ? s.jointRates[i] : 0.0;
    rows.push_back(
        {tr("dq/dt %1 (%2)")
             .arg(QString::fromStdString(model.joints()[static_cast<std::size_t>(i)].name), unit),
         state.qd[i] * scale, delta * scale, 3, true, Term::JointRate});
  }
  const std::array<QString, 3> names{tr("v_x (m/s)"), tr("v_y (m/s)"), tr("ω_z (rad/s)")};
  for (int k = 0; k < 3; ++k)
    rows.push_back({names[static_cast<std::size_t>(k)], state.platform.velocity[k],
                    s.platformVelocityChange[k], 5, true, Term::PlatformVelocity});
  replaceRows(static_cast<int>(rows.size()), [&] { rows_ = std::move(rows); });
}

int SuggestionModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SuggestionModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : 3;
}

QVariant SuggestionModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Row& row = rows_[static_cast<std::size_t>(index.row())];
  const int column = index.column();
  if (role == kValueRole)
    return column == 0 ? QVariant() : QVariant(column == 1 ? row.now : row.next);
  if (role == Qt::TextAlignmentRole && column > 0)
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ToolTipRole) return definitionTip(row.term);
  if (role != Qt::DisplayRole) return {};
  if (column == 0) return row.name;
  // The "now" column of a change row keeps one decimal fewer than the change.
  if (column == 1) return number(row.now, row.signedChange ? row.decimals - 1 : row.decimals);
  return (row.signedChange && row.next >= 0 ? "+" : "") + number(row.next, row.decimals);
}

QVariant SuggestionModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return std::array{tr("quantity"), tr("now"),
                    tr("suggested / expected")}[static_cast<std::size_t>(section)];
}

}  // namespace tipover::studio
