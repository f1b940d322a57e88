// √σ and TOM_max while the user edits or a scenario plays: in live editing one sample per
// evaluation against the edit's number (idle time takes no room and forgets nothing); while
// the document plays a scenario or an auto-avoid run, the simulated history up to the instant
// shown, against simulated time (the axis spanning the whole run). The samples are a
// HistoryModel; the chart reads it at a bounded rate and replaces whole point lists
// (replace()), the CSV export writes it. Pause, clear, and how many edits the chart shows.
// A run played with a baseline (the teaching preset) shows the baseline dashed beside it, in
// the chart and the CSV.
#pragma once

#include <QAbstractTableModel>
#include <QTimer>
#include <QWidget>
#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QDoubleSpinBox;
class QPushButton;
class QIODevice;

namespace tipover {
struct SimulationHistory;
}

namespace tipover::studio {

class StudioDocument;

struct HistorySample {
  double time = 0.0;        // s in a simulation; the edit's number (1, 2, …) while editing
  double sqrtSigma = 0.0;   // √σ, N·m
  double tomMax = 0.0;      // N·m
  std::vector<double> tom;  // per axis, N·m
};

// The samples as a table, one row each: time (s) or edit number, √σ, TOM_max and the TOM of every
// axis (N·m). Live samples are kept here; a simulation's are read from its history, up to the
// instant shown, without a copy (the history must outlive showSimulation's use: clear() or
// another showSimulation() before it goes).
class HistoryModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Time, SqrtSigma, TomMax, FirstTom };

  explicit HistoryModel(QObject* parent = nullptr);
  void append(HistorySample sample);  // live; past 200 000 samples the oldest tenth goes
  void clear();
  void showSimulation(const SimulationHistory& history, int lastSample);
  [[nodiscard]] bool showsSimulation() const { return simulation_ != nullptr; }
  [[nodiscard]] double value(int row, int column) const;  // NaN for an axis a sample lacks

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  std::vector<HistorySample> live_;
  const SimulationHistory* simulation_ = nullptr;
  int simulationRows_ = 0;
  int axes_ = 0;
};

class SigmaHistory : public QWidget {
  Q_OBJECT

 public:
  explicit SigmaHistory(StudioDocument* document, QWidget* parent = nullptr);

  [[nodiscard]] const HistoryModel* model() const { return model_; }
  void clear();
  void setPaused(bool paused);
  // time_s (edit, live), sqrt_sigma_Nm, tom_max_Nm, tom_axis_<i>_Nm…, one row per sample.
  [[nodiscard]] QString csv() const;
  void refreshNow();
  [[nodiscard]] QChart* chart() const;
  [[nodiscard]] QChartView* chartView() const { return view_; }
  // The run without avoidance beside a played run that has one (the teaching preset): √σ and
  // TOM_max dashed, up to the instant shown; empty otherwise.
  [[nodiscard]] QLineSeries* baselineSqrtSigma() const { return baselineSqrtSigma_; }
  [[nodiscard]] QLineSeries* baselineTomMax() const { return baselineTomMax_; }

 private:
  void onEvaluated();
  void addBaselineSeries(QChart* chart);
  void refreshBaseline(double& sigmaHigh, double& tomLow, double& tomHigh);
  void nameSeries(bool baseline);  // "√σ (N·m)", or "√σ, scheme 3" and "√σ, without avoidance"

  StudioDocument* document_;
  QChartView* view_;
  QLineSeries* sqrtSigma_;
  QLineSeries* tomMax_;
  QLineSeries* baselineSqrtSigma_;
  QLineSeries* baselineTomMax_;
  QValueAxis* timeAxis_;
  QValueAxis* sigmaAxis_;
  QValueAxis* tomAxis_;
  QDoubleSpinBox* window_;
  QPushButton* pause_;
  QTimer redraw_;
  HistoryModel* model_;
  int edits_ = 0;             // live samples since the last clear
  double timeAxisEnd_ = 0.0;  // s: the simulation's end while one is shown
  bool paused_ = false;
};

}  // namespace tipover::studio
