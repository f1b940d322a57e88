#include "tipover/widgets/teaching.hpp"

#include <QEvent>

#include "tipover/app/travel.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/scene/tilt.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

constexpr int kFrameIntervalMs = 16;

Tone bannerTone(const Report& report) {
  return report.tomMax > 0.0 ? Tone::Bad : statusTone(report.status);
}

}  // namespace

StatusBanner::StatusBanner(StudioDocument* document, QWidget* view)
    : QLabel(view), document_(document) {
  QFont font = this->font();
  font.setPointSize(28);
  font.setBold(true);
  setFont(font);
  setAlignment(Qt::AlignCenter);
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setToolTip(definitionTip(Term::AvoidanceStatus));
  view->installEventFilter(this);
  connect(document_, &StudioDocument::evaluated, this, &StatusBanner::refresh);
  refresh();
}

bool StatusBanner::eventFilter(QObject* watched, QEvent* event) {
  if (watched == parent() && event->type() == QEvent::Resize) place();
  return QLabel::eventFilter(watched, event);
}

void StatusBanner::refresh() {
  if (!document_->hasRobot()) {
    clear();
    return;
  }
  const Report& report = document_->report();
  setText(QString::fromStdString(statusBanner(report)));
  const QColor color = toneColor(bannerTone(report));
  setStyleSheet(QString("QLabel { color: white; background: rgba(%1, %2, %3, 215); "
                        "border-radius: 8px; padding: 4px 24px; }")
                    .arg(color.red())
                    .arg(color.green())
                    .arg(color.blue()));
  place();
}

void StatusBanner::place() {
  const auto* view = parentWidget();
  adjustSize();
  move((view->width() - width()) / 2, 10);
  raise();
}

ExplainCaption::ExplainCaption(StudioDocument* document, QWidget* parent)
    : QLabel(parent), document_(document) {
  setWordWrap(true);
  setTextInteractionFlags(Qt::TextSelectableByMouse);
  setContentsMargins(10, 4, 10, 4);
  setStyleSheet("QLabel { background: white; color: rgb(30, 30, 40); }");
  setToolTip(
      tr("Why the critical axis is critical: its tip-over moment (Eqs. 30–31) split into the "
         "weight, the platform's motion, the arm's motion, the payload and the tool force."));
  connect(document_, &StudioDocument::evaluated, this, &ExplainCaption::refresh);
  refresh();
}

void ExplainCaption::refresh() {
  const bool shown = document_->hasRobot() && document_->scene().explain.has_value();
  setText(shown ? QString::fromStdString(document_->scene().explain->sentence) : QString());
  setVisible(shown);
}

TipIllustration::TipIllustration(StudioDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
  frames_.setInterval(kFrameIntervalMs);
  connect(&frames_, &QTimer::timeout, this, &TipIllustration::advance);
  connect(document_, &StudioDocument::evaluated, this, &TipIllustration::onEvaluated);
}

const Scene& TipIllustration::scene() const { return active() ? tilted_ : document_->scene(); }

QString TipIllustration::caption() const {
  if (!active()) return {};
  return tr("illustration: tipping about %1 (the model ends at TOM_max = 0)")
      .arg(QString::fromStdString(document_->model().axisName(axis_)));
}

void TipIllustration::onEvaluated() {
  const bool tipping =
      document_->hasRobot() && document_->playback() && document_->report().tomMax > 0.0;
  if (!tipping) {
    if (active()) {
      clock_.invalidate();
      frames_.stop();
      angle_ = 0.0;
      emit changed();
    }
    return;
  }
  if (!active()) {
    axis_ = document_->report().tomMaxAxis;
    clock_.start();
    frames_.start();
  }
  advance();
}

void TipIllustration::advance() {
  const double t = static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  angle_ = tipIllustrationAngle(t);
  if (angle_ >= kTipIllustrationRestAngle) frames_.stop();
  tilted_ = document_->scene();
  tiltAboutAxis(tilted_, axis_, static_cast<float>(angle_));
  emit changed();
}

}  // namespace tipover::studio
