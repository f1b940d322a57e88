// Qt item models over the StudioDocument's results, read by the result tables (QTableView)
// and charts (model mappers) instead of each refilling its own widgets. Each follows the
// document: evaluated() changes its cells (dataChanged), robotChanged() its shape (a reset).
// The cells hold the core's numbers, formatted; no physics here. ValueRole gives a cell's
// number unformatted.
#pragma once

#include <QAbstractTableModel>
#include <QColor>
#include <QString>
#include <functional>
#include <vector>

#include "tipover/app/definitions.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"

namespace tipover::studio {

class StudioDocument;

inline constexpr int kValueRole = Qt::UserRole;  // the cell's number, a double

// The colour a verdict is written in.
enum class Tone { Good, Warn, Bad, Neutral };
[[nodiscard]] QColor toneColor(Tone tone);
[[nodiscard]] Tone statusTone(TipOverStatus status);

// A number's tooltip: its definition and the paper's equation (tipover/app/definitions.hpp).
[[nodiscard]] QString definitionTip(Term term);

// What the three models share: they follow one document.
class DocumentTableModel : public QAbstractTableModel {
  Q_OBJECT

 protected:
  explicit DocumentTableModel(StudioDocument* document, QObject* parent);
  // Runs `assign`, which leaves `rows` rows: a reset when their number changes, else every
  // cell's dataChanged.
  void replaceRows(int rows, const std::function<void()>& assign);

  StudioDocument* document_;
};

// One row per tip-over axis: its name, TOM, TOM_opt, ΔTOM and the normal force at its first
// contact (polygon vertex i), then Algorithm 1's reading of the TOM. The last three columns
// are for the TOM bars (QVBarModelMapper): the axis's TOM in the column of its state, 0 in the
// other two.
class AxesModel : public DocumentTableModel {
  Q_OBJECT

 public:
  enum Column {
    Axis,
    Tom,
    TomOpt,
    DeltaTom,
    SupportForce,
    State,
    TomSafe,
    TomTriggerBand,
    TomPastTom1,
    ColumnCount
  };

  explicit AxesModel(StudioDocument* document, QObject* parent = nullptr);
  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  [[nodiscard]] double value(int axis, int column) const;
  void onEvaluated();

  int rows_ = 0;
};

// One criterion judged on the report: its name, value and verdict as shown, a tip, a tone.
struct CriterionRow {
  QString name, value, verdict, tip;  // tip: the definition (definitionTip) and any detail
  Tone tone = Tone::Neutral;
};
// The criteria side by side (TOM, √σ, ZMP, force-angle, moment-height, support forces,
// traction) as the table shows them: numbers formatted, verdicts as the app layer decides them
// (tipover/app/verdicts.hpp).
[[nodiscard]] std::vector<CriterionRow> criteriaRows(const Model& model, const Report& report);

// criteriaRows() for the document's report: criterion, value, verdict.
class CriteriaModel : public DocumentTableModel {
  Q_OBJECT

 public:
  explicit CriteriaModel(StudioDocument* document, QObject* parent = nullptr);
  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  void onEvaluated();

  std::vector<CriterionRow> rows_;
};

// Algorithm 1's suggestion beside the state: σ, √σ and TOM_max now and one period later, each
// joint's rate and its suggested change Δq̇ (°/s, mm/s for a prismatic joint), and the platform
// velocity with its change Δξ.
class SuggestionModel : public DocumentTableModel {
  Q_OBJECT

 public:
  explicit SuggestionModel(StudioDocument* document, QObject* parent = nullptr);
  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  struct Row {
    QString name;
    double now = 0.0, next = 0.0;  // in the row's display unit
    int decimals = 2;
    bool signedChange = false;  // `next` is a change, written with its sign
    Term term = Term::Sigma;    // its definition, the row's tooltip
  };
  void onEvaluated();

  std::vector<Row> rows_;
};

}  // namespace tipover::studio
