#include "tipover/widgets/avoidance_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "tipover/app/recovery_words.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {
QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }
}  // namespace

AvoidancePanel::AvoidancePanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      scheme_(new QComboBox),
      period_(new QDoubleSpinBox),
      status_(new QLabel),
      action_(new QLabel),
      reason_(new QLabel),
      recovery_(new QLabel),
      stepPrediction_(new QLabel),
      table_(makeReadOnlyTable(new SuggestionModel(document, this))),
      step_(new QPushButton(tr("Apply one step"))),
      autoAvoid_(new QPushButton(tr("Auto-avoid"))),
      duration_(new QDoubleSpinBox) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* form = new QFormLayout;
  scheme_->addItem(tr("1: hold the arm"), static_cast<int>(AvoidanceScheme::None));
  scheme_->addItem(tr("2: adjust the arm"), static_cast<int>(AvoidanceScheme::ArmAdjustment));
  scheme_->addItem(tr("3: arm and platform"), static_cast<int>(AvoidanceScheme::ArmAndPlatform));
  scheme_->setToolTip(
      tr("The paper's schemes (Section V.A): which of the arm and the platform the avoidance may "
         "move. One setting with the scenario panel's; while a run plays, the run's own."));
  period_->setRange(0.1, 100.0);
  period_->setDecimals(1);
  period_->setSuffix(" ms");
  period_->setToolTip(tr("Δt: one control period; the suggestion is a change over this time."));
  form->addRow(tr("scheme"), scheme_);
  form->addRow(tr("period Δt"), period_);
  form->addRow(tr("status"), status_);
  form->addRow(tr("action"), action_);
  form->addRow(tr("reason"), reason_);
  reason_->setWordWrap(true);
  status_->setToolTip(definitionTip(Term::AvoidanceStatus));
  action_->setToolTip(definitionTip(Term::AvoidanceAction));
  reason_->setToolTip(definitionTip(Term::AvoidanceReason));
  layout->addLayout(form);
  layout->addWidget(table_);
  table_->setToolTip(tr(
      "Suggested joint-rate changes Δ(dq/dt) (Eq. 36), platform velocity change Δξ, and σ, √σ and "
      "TOM_max now and one period later with the suggestion followed."));
  addStepAndAutoAvoid(layout);

  connect(autoAvoid_, &QPushButton::clicked, this, [this] {
    if (autoAvoidActive_) {
      emit stopRequested();
      return;
    }
    ScenarioSource source;
    source.autoAvoidSeconds = duration_->value();
    emit runRequested(source);
  });
  connect(step_, &QPushButton::clicked, document_, &StudioDocument::applySuggestion);
  connect(scheme_, &QComboBox::currentIndexChanged, this, &AvoidancePanel::writeOptions);
  connect(period_, &QDoubleSpinBox::valueChanged, this, &AvoidancePanel::writeOptions);
  connect(document_, &StudioDocument::evaluated, this, &AvoidancePanel::refresh);
  refresh();
}

void AvoidancePanel::addStepAndAutoAvoid(QVBoxLayout* layout) {
  recovery_->setWordWrap(true);
  recovery_->setToolTip(
      tr("At stop (TOM_max past TOM_1 or traction lacking): the platform's deceleration "
         "(jerk-limited, never reversing through standstill) and the arm's motion towards least "
         "σ, within the limits, that bring TOM_max below TOM_1 soonest."));
  // Above the table: at stop the way out is what matters first.
  layout->insertWidget(layout->indexOf(table_), recovery_);
  stepPrediction_->setWordWrap(true);
  stepPrediction_->setToolTip(
      tr("The state \"apply one step\" sets, as the core evaluates it: after the step the "
         "panel shows these numbers."));
  layout->insertWidget(layout->indexOf(table_), stepPrediction_);
  step_->setToolTip(
      tr("Follow the suggestion (at stop: the recovery) for one control period: the state "
         "becomes the one predicted, its commanded rates and accelerations included."));
  autoAvoid_->setToolTip(
      tr("Simulate the avoidance from the edited state on the worker thread (the arm holds its "
         "joints, the platform keeps its velocity and braking, stopping at standstill; heading, "
         "slope and payload stay), until safe, Stop or the time set, and play it in real "
         "time."));
  duration_->setRange(0.1, 60.0);
  duration_->setDecimals(1);
  duration_->setValue(2.0);
  duration_->setPrefix(tr("for "));
  duration_->setSuffix(" s");
  duration_->setToolTip(tr("How long the auto-avoid run lasts (simulated time)."));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(step_);
  buttons->addWidget(autoAvoid_);
  buttons->addWidget(duration_);
  layout->addLayout(buttons);
}

void AvoidancePanel::writeOptions() {
  Parameters parameters = document_->editedParameters();
  const auto scheme = static_cast<AvoidanceScheme>(scheme_->currentData().toInt());
  const double period = period_->value() / 1000.0;
  if (scheme == parameters.scheme && period == parameters.period) return;
  parameters.scheme = scheme;
  parameters.period = period;
  document_->setParameters(parameters, tr("avoidance scheme and period"));
}

void AvoidancePanel::refresh() {
  // The document's parameters are the one source of the scheme: the run's while one plays.
  const Parameters& parameters = document_->parameters();
  const Playback* playback = document_->playback();
  {
    const QSignalBlocker a(scheme_), b(period_);
    scheme_->setCurrentIndex(scheme_->findData(static_cast<int>(parameters.scheme)));
    period_->setValue(parameters.period * 1000.0);
  }
  scheme_->setEnabled(playback == nullptr);
  period_->setEnabled(playback == nullptr);
  if (!document_->hasRobot()) return;
  const Suggestion& s = document_->suggestion();
  // While a run plays: what the simulator's Algorithm 1 did at the instant, under its scheme.
  const TipOverStatus status =
      playback ? playback->simulation.history.status[static_cast<std::size_t>(playback->sample)]
               : s.status;
  const AvoidanceAction action =
      playback ? playback->simulation.history.action[static_cast<std::size_t>(playback->sample)]
               : s.action;
  status_->setText(playback ? tr("%1 (in the run, %2)")
                                  .arg(QString::fromUtf8(toString(status)),
                                       QString::fromUtf8(toString(parameters.scheme)))
                            : QString::fromUtf8(toString(status)));
  QPalette palette = status_->palette();
  palette.setColor(QPalette::WindowText, toneColor(statusTone(status)));
  status_->setPalette(palette);
  QFont bold = status_->font();
  bold.setBold(true);
  status_->setFont(bold);
  action_->setText(QString::fromUtf8(toString(action)));
  reason_->setText(QString::fromUtf8(toString(s.reason)));
  refreshStep();
}

void AvoidancePanel::refreshStep() {
  const RecoveryPlan& plan = document_->recovery();
  recovery_->setVisible(plan.needed);
  if (plan.needed) {
    const RecoveryWords words = recoveryWords(plan);
    recovery_->setText(tr("<b>Recovery:</b> %1.<br>Platform: %2.<br>Arm: %3.")
                           .arg(QString::fromStdString(words.outcome),
                                QString::fromStdString(words.platform),
                                QString::fromStdString(words.arm)));
  }
  step_->setEnabled(document_->hasStep());
  stepPrediction_->setVisible(document_->playback() == nullptr);
  const Suggestion& s = document_->suggestion();
  stepPrediction_->setText(
      document_->hasStep()
          ? tr("One step (%1 ms): TOM_max %2 → %3 N·m, √σ %4 → %5 N·m")
                .arg(number(document_->parameters().period * 1000.0, 1), number(s.tomMax, 2),
                     number(document_->stepTomMax(), 2), number(std::sqrt(s.sigma), 2),
                     number(std::sqrt(std::max(0.0, document_->stepSigma())), 2))
          : tr("Nothing to apply: %1.")
                .arg(s.status == TipOverStatus::Safe
                         ? tr("the margin is beyond TOM_2")
                         : tr("no step within the limits lowers TOM_max")));
}

void AvoidancePanel::setAutoAvoidActive(bool active) {
  autoAvoidActive_ = active;
  autoAvoid_->setText(active ? tr("Stop auto-avoid") : tr("Auto-avoid"));
}

}  // namespace tipover::studio
