#include "tipover/widgets/timeline.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <array>

#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

constexpr int kFrameIntervalMs = 16;  // about 60 frames a second while playing
constexpr std::array<double, 6> kSpeeds = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int kRealTimeSpeedIndex = 3;

QToolButton* toolButton(QStyle::StandardPixmap icon, const QString& tip) {
  auto* button = new QToolButton;
  button->setIcon(button->style()->standardIcon(icon));
  button->setToolTip(tip);
  button->setAutoRaise(true);
  return button;
}

}  // namespace

TimelinePanel::TimelinePanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      case_(new QComboBox),
      scheme_(new QComboBox),
      lambda_(new QDoubleSpinBox),
      title_(new QLabel),
      back_(toolButton(QStyle::SP_MediaSkipBackward, tr("One sample back"))),
      play_(toolButton(QStyle::SP_MediaPlay, tr("Play or pause the scenario"))),
      forward_(toolButton(QStyle::SP_MediaSkipForward, tr("One sample forward"))),
      slider_(new QSlider(Qt::Horizontal)),
      time_(new QLabel),
      speed_(new QComboBox),
      live_(new QPushButton(tr("Back to live"))) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);

  auto* source = new QHBoxLayout;
  fillCaseChoices();
  auto* run = new QPushButton(tr("Run"));
  run->setToolTip(tr("Simulate the case with the core's closed-loop simulator and play it here."));
  auto* open = new QPushButton(tr("Open file…"));
  open->setToolTip(tr("Simulate a scenario file (docs/scenario-format.md) and play it here."));
  // The choices shrink (their text elided) rather than widen the window; the title wraps.
  for (QComboBox* box : {case_, scheme_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(8);
  }
  source->addWidget(case_, 1);
  source->addWidget(scheme_, 1);
  source->addWidget(lambda_);
  source->addWidget(run);
  source->addWidget(open);
  layout->addLayout(source);
  title_->setWordWrap(true);
  layout->addWidget(title_);

  auto* transport = new QHBoxLayout;
  slider_->setToolTip(tr("Scrub through the recorded instants."));
  time_->setToolTip(tr("The simulated time shown, and the run's duration."));
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance("t = 00.000 s / 00.000 s") + 8);
  for (double factor : kSpeeds) speed_->addItem(QString("%1×").arg(factor), factor);
  speed_->setCurrentIndex(kRealTimeSpeedIndex);
  speed_->setToolTip(tr("Playback speed: simulated seconds per second of wall-clock time."));
  live_->setToolTip(
      tr("Stop showing the scenario and go on editing the state you had before it. "
         "Editing any value while a scenario is shown also goes live, from the instant shown."));
  transport->addWidget(back_);
  transport->addWidget(play_);
  transport->addWidget(forward_);
  transport->addWidget(slider_, 1);
  transport->addWidget(time_);
  transport->addWidget(speed_);
  transport->addWidget(live_);
  layout->addLayout(transport);

  frames_.setInterval(kFrameIntervalMs);
  connect(&frames_, &QTimer::timeout, this, &TimelinePanel::advance);
  connect(case_, &QComboBox::currentIndexChanged, this,
          [this] { lambda_->setEnabled(case_->currentData().toInt() == 1); });
  connect(run, &QPushButton::clicked, this, [this] { emit runRequested(selectedPaperCase()); });
  connect(open, &QPushButton::clicked, this, &TimelinePanel::openFileRequested);
  connect(play_, &QToolButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
  connect(back_, &QToolButton::clicked, this, [this] { stepBy(-1); });
  connect(forward_, &QToolButton::clicked, this, [this] { stepBy(1); });
  connect(slider_, &QSlider::valueChanged, this, &TimelinePanel::seek);
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
    if (isPlaying()) play();  // restart the clock at the new speed from the instant shown
  });
  connect(live_, &QPushButton::clicked, document_, &StudioDocument::leaveScenario);
  connect(document_, &StudioDocument::scenarioChanged, this, &TimelinePanel::onScenarioChanged);
  connect(document_, &StudioDocument::evaluated, this, &TimelinePanel::showInstant);
  connect(document_, &StudioDocument::evaluated, this, &TimelinePanel::showScheme);
  connect(scheme_, &QComboBox::currentIndexChanged, this, [this] {
    Parameters parameters = document_->editedParameters();
    parameters.scheme = static_cast<AvoidanceScheme>(scheme_->currentData().toInt());
    if (document_->hasRobot() && parameters.scheme != document_->editedParameters().scheme)
      document_->setParameters(parameters, tr("avoidance scheme"));
  });

  selectPaperCase({3, AvoidanceScheme::ArmAdjustment, kPaperCase1DefaultLambda, {}});
  showScheme();
  onScenarioChanged();
}

void TimelinePanel::fillCaseChoices() {
  case_->addItem(tr("case 1: v_x = 0.04 λ t, arm at q0"), 1);
  case_->addItem(tr("case 2: 5° slope, tool on a circle"), 2);
  case_->addItem(tr("case 3: v_x = 0.1 m/s, arm at q0"), 3);
  case_->addItem(tr("case 4: as case 3 (the paper's scheme 3 run)"), 4);
  case_->setToolTip(
      tr("The simulations of the paper's Section V.A: 2 s at the 1 ms planning cycle."));
  scheme_->addItem(tr("scheme 1: no avoidance"), 1);
  scheme_->addItem(tr("scheme 2: arm adjustment (Eq. 36)"), 2);
  scheme_->addItem(tr("scheme 3: arm and platform (Algorithm 1)"), 3);
  scheme_->setToolTip(
      tr("The avoidance layered on the task: one setting with the avoidance panel's; while a run "
         "plays, the run's own."));
  lambda_->setRange(0.0, 1.0);
  lambda_->setSingleStep(0.05);
  lambda_->setDecimals(2);
  lambda_->setPrefix(tr("λ = "));
  lambda_->setToolTip(tr("Case 1's acceleration factor: v_x = 0.04 λ t (Fig. 5(a) uses 0 … 0.2)."));
}

ScenarioSource TimelinePanel::selectedPaperCase() const {
  ScenarioSource source;
  source.paperCase = case_->currentData().toInt();
  source.scheme = static_cast<AvoidanceScheme>(scheme_->currentData().toInt());
  source.lambda = lambda_->value();
  return source;
}

void TimelinePanel::selectPaperCase(const ScenarioSource& source) {
  if (!source.isPaperCase()) return;
  case_->setCurrentIndex(case_->findData(source.paperCase));
  lambda_->setValue(source.lambda);
  lambda_->setEnabled(source.paperCase == 1);
}

double TimelinePanel::speed() const { return speed_->currentData().toDouble(); }

void TimelinePanel::setSpeed(double factor) {
  const int index = speed_->findData(factor);
  if (index >= 0) speed_->setCurrentIndex(index);
}

void TimelinePanel::play() {
  const Playback* playback = document_->playback();
  if (!playback) return;
  if (playback->sample == playback->samples() - 1)
    document_->showScenarioSample(0);  // replay from the start
  playedFrom_ = playback->time();
  clock_.start();
  frames_.start();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void TimelinePanel::pause() {
  frames_.stop();
  clock_.invalidate();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void TimelinePanel::advance() {
  const Playback* playback = document_->playback();
  if (!playback) {
    pause();
    return;
  }
  const double time = playedFrom_ + speed() * static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  document_->showScenarioTime(std::min(time, playback->duration()));
  if (time >= playback->duration()) pause();
}

void TimelinePanel::stepBy(int samples) {
  pause();
  if (const Playback* playback = document_->playback())
    document_->showScenarioSample(playback->sample + samples);
}

void TimelinePanel::seek(int sample) {
  const Playback* playback = document_->playback();
  if (!playback || sample == playback->sample) return;
  document_->showScenarioSample(sample);
  if (isPlaying()) play();  // go on playing from the instant chosen
}

void TimelinePanel::onScenarioChanged() {
  const Playback* playback = document_->playback();
  if (!playback) pause();
  for (QWidget* control :
       std::initializer_list<QWidget*>{back_, play_, forward_, slider_, speed_, live_}) {
    control->setEnabled(playback != nullptr);
  }
  if (playback) {
    const QSignalBlocker blocker(slider_);
    slider_->setRange(0, playback->samples() - 1);
    slider_->setPageStep(std::max(1, playback->samples() / 20));
    selectPaperCase(playback->source);
    title_->setText(tr("<b>%1</b>: %2 samples, Δt = %3 ms, simulated in %4 ms")
                        .arg(playback->source.title().toHtmlEscaped())
                        .arg(playback->samples())
                        .arg(playback->scenario.parameters.period * 1e3, 0, 'g', 3)
                        .arg(playback->simulationMilliseconds, 0, 'f', 0));
  } else {
    title_->setText(tr("Live editing. Run a paper case or open a scenario file to play it."));
  }
  showInstant();
}

void TimelinePanel::showScheme() {
  const QSignalBlocker blocker(scheme_);
  scheme_->setCurrentIndex(scheme_->findData(static_cast<int>(document_->parameters().scheme)));
  scheme_->setEnabled(document_->playback() == nullptr);
}

void TimelinePanel::showInstant() {
  const Playback* playback = document_->playback();
  if (!playback) {
    time_->setText(tr("t = – s"));
    return;
  }
  const QSignalBlocker blocker(slider_);
  slider_->setValue(playback->sample);
  time_->setText(
      tr("t = %1 s / %2 s").arg(playback->time(), 0, 'f', 3).arg(playback->duration(), 0, 'f', 3));
}

SimulationProgress::SimulationProgress(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      title_(new QLabel),
      bar_(new QProgressBar),
      cancel_(new QPushButton(tr("Cancel"))) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(title_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  bar_->setRange(0, 1000);
  bar_->setTextVisible(true);
  bar_->setFormat("%p %");
  bar_->setFixedWidth(160);
  cancel_->setToolTip(tr("Stop the simulation; what was shown stays."));
  hide();
  connect(cancel_, &QPushButton::clicked, document, &StudioDocument::cancelSimulation);
  connect(document, &StudioDocument::simulationStarted, this, &SimulationProgress::onStarted);
  connect(document, &StudioDocument::simulationProgressed, this, [this](double fraction) {
    bar_->setValue(static_cast<int>(std::lround(fraction * 1000)));
  });
  for (auto done : {&StudioDocument::simulationFinished, &StudioDocument::simulationCancelled}) {
    connect(document, done, this, &QWidget::hide);
  }
  connect(document, &StudioDocument::simulationFailed, this, &QWidget::hide);
}

void SimulationProgress::onStarted(const QString& title) {
  title_->setText(tr("Simulating %1").arg(title));
  bar_->setValue(0);
  show();
}

}  // namespace tipover::studio
