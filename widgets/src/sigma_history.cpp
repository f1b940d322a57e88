#include "tipover/widgets/sigma_history.hpp"

#include "tipover/core/simulate.hpp"
#include "tipover/io/csv.hpp"
#include "tipover/widgets/playback.hpp"
#include "tipover/widgets/studio_document.hpp"

#include <QChart>
#include <QChartView>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tipover::studio {

namespace {
constexpr std::size_t kMaxSamples = 200000;
}

SigmaHistory::SigmaHistory(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      view_(new QChartView),
      sqrtSigma_(new QLineSeries),
      tomMax_(new QLineSeries),
      timeAxis_(new QValueAxis),
      sigmaAxis_(new QValueAxis),
      tomAxis_(new QValueAxis),
      window_(new QDoubleSpinBox),
      pause_(new QPushButton(tr("Pause"))) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* chart = new QChart;
  chart->setTitle(tr("TOM transfer √σ and TOM_max over time"));
  chart->setMargins(QMargins(4, 4, 18, 4));  // room for the right axis's title
  sqrtSigma_->setName(tr("√σ (N·m)"));
  tomMax_->setName(tr("TOM_max (N·m)"));
  sqrtSigma_->setPen(QPen(QColor(40, 90, 200), 2));
  tomMax_->setPen(QPen(QColor(210, 90, 20), 2));
  chart->addSeries(sqrtSigma_);
  chart->addSeries(tomMax_);
  timeAxis_->setTitleText(tr("time (s)"));
  sigmaAxis_->setTitleText(tr("√σ (N·m)"));
  tomAxis_->setTitleText(tr("TOM_max"));  // the legend gives the unit; a longer title is cut
  sigmaAxis_->setLabelFormat("%.0f");
  tomAxis_->setLabelFormat("%.0f");
  timeAxis_->setLabelFormat("%.1f");
  chart->addAxis(timeAxis_, Qt::AlignBottom);
  chart->addAxis(sigmaAxis_, Qt::AlignLeft);
  chart->addAxis(tomAxis_, Qt::AlignRight);
  sqrtSigma_->attachAxis(timeAxis_);
  sqrtSigma_->attachAxis(sigmaAxis_);
  tomMax_->attachAxis(timeAxis_);
  tomMax_->attachAxis(tomAxis_);
  chart->legend()->setAlignment(Qt::AlignBottom);
  view_->setChart(chart);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumSize(300, 200);
  view_->setToolTip(tr("√σ, the TOM transfer away from the balanced configuration (Eq. 35), and the largest "
                       "tip-over moment TOM_max, sampled at every change while you drag or a scenario plays."));
  layout->addWidget(view_);

  auto* controls = new QHBoxLayout;
  pause_->setCheckable(true);
  pause_->setToolTip(tr("Stop recording new samples; the chart keeps what it has."));
  auto* clear = new QPushButton(tr("Clear"));
  clear->setToolTip(tr("Forget every sample."));
  window_->setRange(1.0, 3600.0);
  window_->setValue(30.0);
  window_->setSuffix(" s");
  window_->setToolTip(tr("Length of the time window the chart shows."));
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
  clock_.start();
}

QChart* SigmaHistory::chart() const { return view_->chart(); }

void SigmaHistory::clear() {
  samples_.clear();
  timeAxisEnd_ = 0.0;
  clock_.restart();
  refreshNow();
}

void SigmaHistory::setPaused(bool paused) {
  paused_ = paused;
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
}

void SigmaHistory::onEvaluated() {
  if (const Playback* playback = document_->playback()) {
    showSimulation(playback->simulation.history, playback->time());
  } else {
    addSample();
  }
}

void SigmaHistory::addSample() {
  if (paused_ || !document_->hasRobot()) return;
  const Report& report = document_->report();
  if (samples_.size() >= kMaxSamples) samples_.erase(samples_.begin(), samples_.begin() + kMaxSamples / 10);
  samples_.push_back({static_cast<double>(clock_.nsecsElapsed()) / 1e9, std::sqrt(report.sigma), report.tomMax, report.tom});
  if (!redraw_.isActive()) redraw_.start();
}

void SigmaHistory::showSimulation(const SimulationHistory& history, double untilTime) {
  samples_.clear();
  for (int k = 0; k < history.samples() && history.time[k] <= untilTime + 1e-12; ++k) {
    std::vector<double> tom(history.tom.rows());
    for (int i = 0; i < history.tom.rows(); ++i) tom[i] = history.tom(i, k);
    samples_.push_back({history.time[k], history.sqrtSigma[k], history.tomMax[k], std::move(tom)});
  }
  timeAxisEnd_ = history.time.empty() ? 0.0 : history.time.back();
  if (!redraw_.isActive()) redraw_.start();
}

void SigmaHistory::refreshNow() {
  redraw_.stop();
  const double end = samples_.empty() ? 0.0 : samples_.back().time;
  const double start = std::max(0.0, end - window_->value());
  QList<QPointF> sigmaPoints, tomPoints;
  double sigmaHigh = 1.0, tomLow = 0.0, tomHigh = 0.0;
  bool first = true;
  for (const HistorySample& s : samples_) {
    if (s.time < start) continue;
    sigmaPoints.append({s.time, s.sqrtSigma});
    tomPoints.append({s.time, s.tomMax});
    sigmaHigh = std::max(sigmaHigh, s.sqrtSigma);
    tomLow = first ? s.tomMax : std::min(tomLow, s.tomMax);
    tomHigh = first ? s.tomMax : std::max(tomHigh, s.tomMax);
    first = false;
  }
  // Markers for a few live samples; a simulated history is a dense curve.
  const bool markers = sigmaPoints.size() < 200 && timeAxisEnd_ == 0.0;
  sqrtSigma_->setPointsVisible(markers);
  tomMax_->setPointsVisible(markers);
  sqrtSigma_->replace(sigmaPoints);
  tomMax_->replace(tomPoints);
  timeAxis_->setRange(start, std::max({start + 1.0, end, timeAxisEnd_}));
  sigmaAxis_->setRange(0.0, 1.1 * sigmaHigh);
  const double pad = 0.1 * (tomHigh - tomLow) + 5.0;
  tomAxis_->setRange(tomLow - pad, tomHigh + pad);
}

QString SigmaHistory::csv() const {
  std::size_t axes = 0;
  for (const HistorySample& s : samples_) axes = std::max(axes, s.tom.size());
  std::vector<CsvColumn> columns{{"time_s", {}, {}}, {"sqrt_sigma_Nm", {}, {}}, {"tom_max_Nm", {}, {}}};
  for (std::size_t i = 0; i < axes; ++i) columns.push_back({"tom_axis_" + std::to_string(i + 1) + "_Nm", {}, {}});
  for (const HistorySample& s : samples_) {
    columns[0].numbers.push_back(s.time);
    columns[1].numbers.push_back(s.sqrtSigma);
    columns[2].numbers.push_back(s.tomMax);
    // An axis the robot of that instant did not have is an empty field.
    for (std::size_t i = 0; i < axes; ++i)
      columns[3 + i].numbers.push_back(i < s.tom.size() ? s.tom[i] : std::numeric_limits<double>::quiet_NaN());
  }
  return QString::fromStdString(csvText(columns));
}

}  // namespace tipover::studio
