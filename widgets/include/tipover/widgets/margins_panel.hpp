// The margins of the current instant in words (core computeMargins, worded by the app layer's
// marginSentences): how much more payload, acceleration, braking, yaw rate, slope the state
// takes before avoidance, stop and tipping, each with its limiting axis; and the slope margin
// by heading as a polar plot with the current heading marked and the worst heading labelled.
// Recomputed on every evaluated() (a few µs), redrawn at the charts' bounded rate.
#pragma once

#include <QLabel>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <vector>

#include "tipover/core/margins.hpp"

class QPainter;

namespace tipover::studio {

class StudioDocument;

// Slope (°) that brings TOM_max to each threshold, by heading: 0° up, counterclockwise.
class SlopePolarPlot : public QWidget {
  Q_OBJECT

 public:
  explicit SlopePolarPlot(QWidget* parent = nullptr);
  // The curves of `margins` (slopeHeadings, slopeByHeading, worstSlope) and the heading (rad).
  void show(const Margins& margins, double heading);
  [[nodiscard]] QString worstLabel() const { return worstLabel_; }
  [[nodiscard]] QSize sizeHint() const override { return {320, 320}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void drawLegend(QPainter& p, double baseline);

  std::vector<double> headings_;                                   // rad
  std::vector<std::array<double, kMarginThresholdCount>> slopes_;  // °, NaN: unbounded
  double heading_ = 0.0;
  double worstHeading_ = 0.0;  // rad
  double worstSlope_ = 0.0;    // °
  bool hasWorst_ = false;
  QString worstLabel_;
};

class MarginsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MarginsPanel(StudioDocument* document, QWidget* parent = nullptr);
  ~MarginsPanel() override;

  // What the panel shows, for tests: the headline, then "quantity: text" per sentence.
  [[nodiscard]] QStringList lines() const;
  [[nodiscard]] const SlopePolarPlot* plot() const { return plot_; }

 private:
  void rebuild();
  void refresh();
  void show();

  StudioDocument* document_;
  MarginOptions options_;
  std::unique_ptr<MarginWorkspace> workspace_;
  QLabel* headline_;
  std::vector<QLabel*> quantities_, texts_;
  SlopePolarPlot* plot_;
  QTimer redraw_;
};

}  // namespace tipover::studio
