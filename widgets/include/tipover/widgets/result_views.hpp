// Views of the core's results for the current instant: the support polygon from above, the
// TOM bars and the criteria side by side (the avoidance suggestion: avoidance_panel.hpp). Each
// reads the StudioDocument after evaluated(); none computes physics. The TOM bars redraw at every
// evaluation, so that they move in the frame the polygon moves in.
#pragma once

#include <QColor>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QStringList>
#include <QWidget>
#include <array>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/scene/scene.hpp"
#include "tipover/widgets/avoidance_panel.hpp"

class QAbstractItemModel;
class QBarSet;
class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QPainter;
class QStackedBarSeries;
class QTableView;
class QValueAxis;
class QBarCategoryAxis;

namespace tipover::studio {

class AxesModel;
class StudioDocument;

inline constexpr int kChartRedrawIntervalMs = 40;  // at most 25 redraws a second

// A table of read-only rows sized to their contents, without selection.
[[nodiscard]] QTableView* makeReadOnlyTable(QAbstractItemModel* model);

// The support polygon in frame M seen from above (+x up, +y to the left): contacts with their
// normal forces, axes coloured and labelled with their TOM, the COM's plumb-line foot and the
// ZMP.
class PolygonView : public QWidget {
  Q_OBJECT

 public:
  explicit PolygonView(StudioDocument* document, QWidget* parent = nullptr);
  [[nodiscard]] QPointF toWidget(const Vec2& pointInM) const;  // pixels
  [[nodiscard]] const QStringList& axisLabels() const { return axisLabels_; }
  // Where the axis labels (name and TOM) and the contacts' force labels are drawn: inside
  // the view, none on another (a force label that would cover an axis label is left out).
  [[nodiscard]] QList<QRectF> labelBoxes() const;
  [[nodiscard]] QSize sizeHint() const override { return {340, 300}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Label {
    QRectF box;
    QString text;
    QColor color;
    bool bold = false;
  };
  void refresh();
  [[nodiscard]] std::vector<Label> labels() const;
  [[nodiscard]] QRectF placedBox(const QString& text, const QFont& font, const QPointF& anchor,
                                 const QPointF& away, double gap) const;
  void paintLegend(QPainter& painter, const Report& report) const;

  StudioDocument* document_;
  QStringList axisLabels_;
};

// One bar per tip-over axis (N·m), coloured by Algorithm 1's reading of it, with TOM_1 and
// TOM_2 as lines; below, the axes table (TOM, TOM_opt, ΔTOM, support force, state). Both read
// one AxesModel: the bars through a QVBarModelMapper, the table as a QTableView.
class TomBarsChart : public QWidget {
  Q_OBJECT

 public:
  explicit TomBarsChart(StudioDocument* document, QWidget* parent = nullptr);
  void refreshNow();
  [[nodiscard]] double barValue(int axis) const;  // N·m
  [[nodiscard]] AxisState barState(int axis) const;
  [[nodiscard]] QChart* chart() const;
  [[nodiscard]] QChartView* chartView() const { return view_; }
  [[nodiscard]] QTableView* table() const { return table_; }
  // The colours in words: green, amber, red and what Algorithm 1 does in each.
  [[nodiscard]] QLabel* marginLegend() const { return legend_; }
  void setAxesTableVisible(bool visible);  // the table under the bars

 private:
  void styleBarSets();                          // the mapper's sets, coloured by AxisState
  void explainMargin(const QLineSeries* line);  // a tooltip: what TOM_1 or TOM_2 means
  void showTipsOnHover();                       // a bar's definition (definitionTip) on hover

  QChartView* view_;
  StudioDocument* document_;
  QStackedBarSeries* bars_;
  QLineSeries* tom1Line_;
  QLineSeries* tom2Line_;
  QBarCategoryAxis* categories_;
  QValueAxis* lineX_;
  QValueAxis* valueAxis_;
  AxesModel* axes_;
  QTableView* table_;
  QLabel* legend_;
};

// TOM, ZMP, force-angle, moment-height, support forces and traction, each with its verdict:
// a QTableView on a CriteriaModel.
class CriteriaPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CriteriaPanel(StudioDocument* document, QWidget* parent = nullptr);
  [[nodiscard]] QTableView* table() const { return table_; }

 private:
  QTableView* table_;
};

}  // namespace tipover::studio
