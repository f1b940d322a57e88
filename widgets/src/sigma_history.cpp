#include "tipover/widgets/sigma_history.hpp"

#include <QChart>
#include <QChartView>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "tipover/core/simulate.hpp"
#include "tipover/io/csv.hpp"
#include "tipover/widgets/chart_axes.hpp"
#include "tipover/widgets/playback.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {
constexpr std::size_t kMaxSamples = 200000;
}

HistoryModel::HistoryModel(QObject* parent) : QAbstractTableModel(parent) {}

void HistoryModel::append(HistorySample sample) {
  if (simulation_ != nullptr) clear();
  if (live_.size() >= kMaxSamples) {
    beginRemoveRows({}, 0, kMaxSamples / 10 - 1);
    live_.erase(live_.begin(), live_.begin() + kMaxSamples / 10);
    endRemoveRows();
  }
  if (static_cast<int>(sample.tom.size()) > axes_) {
    beginInsertColumns({}, FirstTom + axes_, FirstTom + static_cast<int>(sample.tom.size()) - 1);
    axes_ = static_cast<int>(sample.tom.size());
    endInsertColumns();
  }
  const int row = rowCount();
  beginInsertRows({}, row, row);
  live_.push_back(std::move(sample));
  endInsertRows();
}

void HistoryModel::clear() {
  beginResetModel();
  live_.clear();
  simulation_ = nullptr;
  simulationRows_ = 0;
  axes_ = 0;
  endResetModel();
}

void HistoryModel::showSimulation(const SimulationHistory& history, int lastSample) {
  beginResetModel();
  live_.clear();
  simulation_ = &history;
  simulationRows_ = std::clamp(lastSample + 1, 0, history.samples());
  axes_ = static_cast<int>(history.tom.rows());
  endResetModel();
}

double HistoryModel::value(int row, int column) const {
  if (simulation_ != nullptr) {
    const auto k = static_cast<std::size_t>(row);
    switch (column) {
      case Time:
        return simulation_->time[k];
      case SqrtSigma:
        return simulation_->sqrtSigma[k];
      case TomMax:
        return simulation_->tomMax[k];
      default:
        return simulation_->tom(column - FirstTom, row);
    }
  }
  const HistorySample& s = live_[static_cast<std::size_t>(row)];
  switch (column) {
    case Time:
      return s.time;
    case SqrtSigma:
      return s.sqrtSigma;
    case TomMax:
      return s.tomMax;
    default: {
      const auto axis = static_cast<std::size_t>(column - FirstTom);
      return axis < s.tom.size() ? s.tom[axis] : std::numeric_limits<double>::quiet_NaN();
    }
  }
}

int HistoryModel::rowCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return simulation_ != nullptr ? simulationRows_ : static_cast<int>(live_.size());
}

int HistoryModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : FirstTom + axes_;
}

QVariant HistoryModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const double v = value(index.row(), index.column());
  if (role == kValueRole) return v;
  if (role != Qt::DisplayRole || std::isnan(v)) return {};
  return QString::number(v, 'f', index.column() == Time ? 3 : 1);
}

QVariant HistoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  if (section == Time) return showsSimulation() ? tr("time (s)") : tr("edit");
  if (section == SqrtSigma) return tr("√σ (N·m)");
  if (section == TomMax) return tr("TOM_max (N·m)");
  return tr("TOM axis %1 (N·m)").arg(section - FirstTom + 1);
}

SigmaHistory::SigmaHistory(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      view_(new QChartView(new QChart)),  // a view made without a chart leaks its own
      sqrtSigma_(new QLineSeries),
      tomMax_(new QLineSeries),
      baselineSqrtSigma_(new QLineSeries),
      baselineTomMax_(new QLineSeries),
      timeAxis_(new QValueAxis),
      sigmaAxis_(new QValueAxis),
      tomAxis_(new QValueAxis),
      window_(new QDoubleSpinBox),
      pause_(new QPushButton(tr("Pause"))),
      model_(new HistoryModel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  QChart* chart = view_->chart();
  chart->setTitle(tr("TOM transfer √σ and TOM_max"));
  chart->setMargins(QMargins(4, 4, 18, 4));  // room for the right axis's title
  sqrtSigma_->setPen(QPen(QColor(40, 90, 200), 2));
  tomMax_->setPen(QPen(QColor(210, 90, 20), 2));
  chart->addSeries(sqrtSigma_);
  chart->addSeries(tomMax_);

  sigmaAxis_->setTitleText(tr("√σ (N·m)"));
  tomAxis_->setTitleText(tr("TOM_max"));  // the legend gives the unit; a longer title is cut
  chart->addAxis(timeAxis_, Qt::AlignBottom);
  chart->addAxis(sigmaAxis_, Qt::AlignLeft);
  chart->addAxis(tomAxis_, Qt::AlignRight);
  sqrtSigma_->attachAxis(timeAxis_);
  sqrtSigma_->attachAxis(sigmaAxis_);
  tomMax_->attachAxis(timeAxis_);
  tomMax_->attachAxis(tomAxis_);
  addBaselineSeries(chart);
  chart->legend()->setAlignment(Qt::AlignBottom);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumSize(300, 200);
  view_->setToolTip(
      tr("√σ, the TOM transfer away from the balanced configuration (Eq. 35), and the largest "
         "tip-over moment TOM_max: one sample per edit while you edit (the axis counts edits), the "
         "simulated history against simulated time while a scenario or auto-avoid plays."));
  layout->addWidget(view_);

  auto* controls = new QHBoxLayout;
  pause_->setCheckable(true);
  pause_->setToolTip(tr("Stop recording new samples; the chart keeps what it has."));
  auto* clear = new QPushButton(tr("Clear"));
  clear->setToolTip(tr("Forget every sample."));
  window_->setRange(10.0, 200000.0);
  window_->setDecimals(0);
  window_->setValue(300.0);
  window_->setSuffix(tr(" edits"));
  window_->setToolTip(
      tr("How many of the last edits the chart shows while editing; a played run is shown "
         "whole."));
  controls->addWidget(pause_);
  controls->addWidget(clear);
  controls->addStretch(1);
  controls->addWidget(new QLabel(tr("window")));
  controls->addWidget(window_);
  layout->addLayout(controls);

  redraw_.setSingleShot(true);
  redraw_.setInterval(100);  // at most 10 redraws a second
  connect(&redraw_, &QTimer::timeout, this, &SigmaHistory::refreshNow);
  connect(pause_, &QPushButton::toggled, this, &SigmaHistory::setPaused);
  connect(clear, &QPushButton::clicked, this, &SigmaHistory::clear);
  connect(window_, &QDoubleSpinBox::valueChanged, this, &SigmaHistory::refreshNow);
  connect(document_, &StudioDocument::evaluated, this, &SigmaHistory::onEvaluated);
  connect(document_, &StudioDocument::robotChanged, this, &SigmaHistory::clear);
  connect(document_, &StudioDocument::scenarioChanged, this, &SigmaHistory::clear);
  refreshNow();
}

QChart* SigmaHistory::chart() const { return view_->chart(); }

void SigmaHistory::clear() {
  model_->clear();
  timeAxisEnd_ = 0.0;
  edits_ = 0;
  refreshNow();
}

void SigmaHistory::setPaused(bool paused) {
  paused_ = paused;
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
}

void SigmaHistory::onEvaluated() {
  if (const Playback* playback = document_->playback()) {
    model_->showSimulation(playback->simulation.history, playback->sample);
    timeAxisEnd_ = playback->duration();
  } else if (!paused_ && document_->hasRobot()) {
    const Report& report = document_->report();
    model_->append(
        {static_cast<double>(++edits_), std::sqrt(report.sigma), report.tomMax, report.tom});
  } else {
    return;
  }
  if (!redraw_.isActive()) redraw_.start();
}

void SigmaHistory::refreshNow() {
  redraw_.stop();
  const int rows = model_->rowCount();
  const double end = rows == 0 ? 0.0 : model_->value(rows - 1, HistoryModel::Time);
  const bool simulated = model_->showsSimulation();
  const double start = simulated ? 0.0 : std::max(0.0, end - window_->value());
  QList<QPointF> sigmaPoints, tomPoints;
  double sigmaHigh = 1.0, tomLow = 0.0, tomHigh = 0.0;
  bool first = true;
  for (int row = 0; row < rows; ++row) {
    const double time = model_->value(row, HistoryModel::Time);
    if (time < start) continue;
    const double sqrtSigma = model_->value(row, HistoryModel::SqrtSigma);
    const double tomMax = model_->value(row, HistoryModel::TomMax);
    sigmaPoints.append({time, sqrtSigma});
    tomPoints.append({time, tomMax});
    sigmaHigh = std::max(sigmaHigh, sqrtSigma);
    tomLow = first ? tomMax : std::min(tomLow, tomMax);
    tomHigh = first ? tomMax : std::max(tomHigh, tomMax);
    first = false;
  }
  // Markers for a few live samples; a simulated history is a dense curve.
  const bool markers = sigmaPoints.size() < 200 && !simulated;
  sqrtSigma_->setPointsVisible(markers);
  tomMax_->setPointsVisible(markers);
  sqrtSigma_->replace(sigmaPoints);
  tomMax_->replace(tomPoints);
  refreshBaseline(sigmaHigh, tomLow, tomHigh);
  timeAxis_->setTitleText(simulated ? tr("simulated time (s)") : tr("edit"));
  setNiceRange(timeAxis_, start, std::max({start + (simulated ? 0.1 : 10.0), end, timeAxisEnd_}));
  setNiceRange(sigmaAxis_, 0.0, sigmaHigh);
  setNiceRange(tomAxis_, tomLow, tomHigh);
}

void SigmaHistory::addBaselineSeries(QChart* chart) {
  // Dashed, in the colours of the run's own curves.
  baselineSqrtSigma_->setPen(QPen(QColor(40, 90, 200), 1.5, Qt::DashLine));
  baselineTomMax_->setPen(QPen(QColor(210, 90, 20), 1.5, Qt::DashLine));
  chart->addSeries(baselineSqrtSigma_);
  chart->addSeries(baselineTomMax_);
  baselineSqrtSigma_->attachAxis(timeAxis_);
  baselineSqrtSigma_->attachAxis(sigmaAxis_);
  baselineTomMax_->attachAxis(timeAxis_);
  baselineTomMax_->attachAxis(tomAxis_);
  nameSeries(false);
}

void SigmaHistory::nameSeries(bool baseline) {
  const Playback* playback = document_->playback();
  const int scheme = playback ? static_cast<int>(playback->scenario.parameters.scheme) : 0;
  sqrtSigma_->setName(baseline ? tr("√σ, scheme %1").arg(scheme) : tr("√σ (N·m)"));
  tomMax_->setName(baseline ? tr("TOM_max, scheme %1").arg(scheme) : tr("TOM_max (N·m)"));
  baselineSqrtSigma_->setName(tr("√σ, without avoidance"));
  baselineTomMax_->setName(tr("TOM_max, without avoidance"));
  for (QLineSeries* series : {baselineSqrtSigma_, baselineTomMax_}) series->setVisible(baseline);
}

void SigmaHistory::refreshBaseline(double& sigmaHigh, double& tomLow, double& tomHigh) {
  const Playback* playback = document_->playback();
  const bool shown = playback && playback->baseline && model_->showsSimulation();
  nameSeries(shown);
  QList<QPointF> sigmaPoints, tomPoints;
  if (shown) {
    const SimulationHistory& h = playback->baseline->history;
    for (int k = 0; k <= playback->sample && k < h.samples(); ++k) {
      const auto i = static_cast<std::size_t>(k);
      sigmaPoints.append({h.time[i], h.sqrtSigma[i]});
      tomPoints.append({h.time[i], h.tomMax[i]});
      sigmaHigh = std::max(sigmaHigh, h.sqrtSigma[i]);
      tomLow = std::min(tomLow, h.tomMax[i]);
      tomHigh = std::max(tomHigh, h.tomMax[i]);
    }
  }
  baselineSqrtSigma_->replace(sigmaPoints);
  baselineTomMax_->replace(tomPoints);
}

QString SigmaHistory::csv() const {
  // Time, √σ, TOM_max and the axes' TOM, as the history model holds them (NaN: an axis the
  // robot of that instant did not have, written as an empty field).
  const int axes = model_->columnCount() - HistoryModel::FirstTom;
  std::vector<CsvColumn> columns{{model_->showsSimulation() ? "time_s" : "edit", {}, {}},
                                 {"sqrt_sigma_Nm", {}, {}},
                                 {"tom_max_Nm", {}, {}}};
  for (int i = 0; i < axes; ++i)
    columns.push_back({"tom_axis_" + std::to_string(i + 1) + "_Nm", {}, {}});
  for (int row = 0; row < model_->rowCount(); ++row) {
    columns[0].numbers.push_back(model_->value(row, HistoryModel::Time));
    for (int column = HistoryModel::SqrtSigma; column < model_->columnCount(); ++column)
      columns[static_cast<std::size_t>(1 + column - HistoryModel::SqrtSigma)].numbers.push_back(
          model_->value(row, column));
  }
  // The run without avoidance at the same instants (the same time step).
  const Playback* playback = document_->playback();
  if (playback && playback->baseline && model_->showsSimulation()) {
    const SimulationHistory& h = playback->baseline->history;
    CsvColumn sigma{"sqrt_sigma_without_avoidance_Nm", {}, {}};
    CsvColumn tom{"tom_max_without_avoidance_Nm", {}, {}};
    for (int row = 0; row < model_->rowCount(); ++row) {
      const bool has = row < h.samples();
      sigma.numbers.push_back(has ? h.sqrtSigma[static_cast<std::size_t>(row)] : NAN);
      tom.numbers.push_back(has ? h.tomMax[static_cast<std::size_t>(row)] : NAN);
    }
    columns.push_back(std::move(sigma));
    columns.push_back(std::move(tom));
  }
  return QString::fromStdString(csvText(columns));
}

}  // namespace tipover::studio
