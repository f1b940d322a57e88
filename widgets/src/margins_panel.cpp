#include "tipover/widgets/margins_panel.hpp"

#include <QFormLayout>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "tipover/app/margin_words.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/result_views.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The threshold's colour in the plot: avoidance, stop, tipping.
QColor thresholdColour(int t) {
  static const QColor colours[kMarginThresholdCount] = {QColor(230, 160, 0), QColor(220, 60, 20),
                                                        QColor(120, 0, 0)};
  return colours[t];
}

// The slope shown for a margin: its value in degrees, NaN when there is none.
double shownSlope(const Margin& margin) {
  return margin.status == MarginStatus::Bounded ? degrees(margin.value) : kNaN;
}

// The plot's outer ring: a multiple of 5° above every finite slope (at most 90°).
double outerRing(const std::vector<std::array<double, kMarginThresholdCount>>& slopes) {
  double high = 5.0;
  for (const auto& row : slopes)
    for (const double s : row)
      if (std::isfinite(s)) high = std::max(high, s);
  return std::min(90.0, 5.0 * std::ceil(high / 5.0));
}

}  // namespace

SlopePolarPlot::SlopePolarPlot(QWidget* parent) : QWidget(parent) { setMinimumSize(260, 300); }

void SlopePolarPlot::show(const Margins& margins, double heading) {
  headings_ = margins.slopeHeadings;
  slopes_.resize(headings_.size());
  for (std::size_t k = 0; k < headings_.size(); ++k)
    for (int t = 0; t < kMarginThresholdCount; ++t)
      slopes_[k][static_cast<std::size_t>(t)] =
          shownSlope(margins.slopeByHeading[k][static_cast<std::size_t>(t)]);
  heading_ = heading;
  // The worst heading of the first threshold still ahead (avoidance, else stop, else tipping).
  int t = 0;
  while (t + 1 < kMarginThresholdCount &&
         margins.worstSlope[static_cast<std::size_t>(t)].status != MarginStatus::Bounded)
    ++t;
  const Margin& worst = margins.worstSlope[static_cast<std::size_t>(t)];
  hasWorst_ = worst.status == MarginStatus::Bounded;
  worstSlope_ = hasWorst_ ? degrees(worst.value) : 0.0;
  worstHeading_ = margins.worstHeading[static_cast<std::size_t>(t)];
  const QString threshold = QString::fromUtf8(toString(static_cast<MarginThreshold>(t)));
  worstLabel_ = hasWorst_ ? tr("worst heading %1°: %2 from a %3° slope")
                                .arg(QString::fromStdString(compactNumber(
                                    std::round(degrees(worstHeading_) * 10.0) / 10.0)))
                                .arg(threshold)
                                .arg(QString::fromStdString(marginNumber(worstSlope_)))
                          : tr("no slope up to 90° tips it at any heading");
  update();
}

void SlopePolarPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetricsF metrics(font());
  const double top = metrics.height() + 4.0, bottom = height() - metrics.height() - 8.0;
  const double radius = std::min(width() * 1.0, bottom - top) / 2.0 - 1.6 * metrics.height();
  if (radius <= 10.0) return;
  const QPointF centre(width() / 2.0, (top + bottom) / 2.0);
  const double ring = outerRing(slopes_);
  // Heading φ (rad) and slope s (°) to pixels: 0° up, counterclockwise.
  const auto at = [&](double phi, double s) {
    const double r = radius * std::min(s, ring) / ring;
    return centre + QPointF(-r * std::sin(phi), -r * std::cos(phi));
  };
  p.setPen(QPen(QColor(200, 200, 200), 1.0));
  for (double s = ring / 3.0; s <= ring + 1e-9; s += ring / 3.0) {
    p.drawEllipse(centre, radius * s / ring, radius * s / ring);
    p.drawText(at(-0.4, s) + QPointF(3, -2), QString::number(s, 'g', 3) + "°");
  }
  for (int d = 0; d < 360; d += 90) {
    const double phi = d * std::numbers::pi / 180.0;
    p.setPen(QPen(QColor(200, 200, 200), 1.0));
    p.drawLine(centre, at(phi, ring));
    const QString label = QString::number(d) + "°" + (d == 0 ? tr(" (uphill)") : "");
    const QPointF end = at(phi, ring * 1.09);
    p.setPen(palette().text().color());
    p.drawText(end - QPointF(metrics.horizontalAdvance(label) / 2.0, -metrics.ascent() / 2.0),
               label);
  }
  for (int t = kMarginThresholdCount - 1; t >= 0; --t) {
    QPainterPath path;
    bool drawing = false;
    for (std::size_t k = 0; k <= headings_.size() && !headings_.empty(); ++k) {
      const std::size_t i = k % headings_.size();  // closed: back to the first heading
      const double s = slopes_[i][static_cast<std::size_t>(t)];
      if (!std::isfinite(s)) {
        drawing = false;
        continue;
      }
      const QPointF point = at(headings_[i], s);
      drawing ? path.lineTo(point) : path.moveTo(point);
      drawing = true;
    }
    p.setPen(QPen(thresholdColour(t), t == 2 ? 2.5 : 1.8));
    p.drawPath(path);
  }
  p.setPen(QPen(QColor(30, 90, 200), 2.0, Qt::DashLine));
  p.drawLine(centre, at(heading_, ring));
  p.setPen(QColor(30, 90, 200));
  p.drawText(at(heading_, ring * 0.6) + QPointF(4, 0), tr("now"));
  if (hasWorst_) {
    const QPointF worst = at(worstHeading_, worstSlope_);
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(thresholdColour(0));
    p.drawEllipse(worst, 5, 5);
    p.drawText(worst + QPointF(7, -7), tr("worst"));
  }
  p.setPen(palette().text().color());
  p.drawText(QPointF(4, metrics.ascent() + 2), worstLabel_);
  drawLegend(p, height() - 6.0);
}

void SlopePolarPlot::drawLegend(QPainter& p, double baseline) {
  const QFontMetricsF metrics(font());
  double x = 4.0;
  for (int t = 0; t < kMarginThresholdCount; ++t) {
    p.setPen(QPen(thresholdColour(t), 2.5));
    p.drawLine(QPointF(x, baseline - metrics.ascent() / 3),
               QPointF(x + 18, baseline - metrics.ascent() / 3));
    const QString label = QString::fromUtf8(toString(static_cast<MarginThreshold>(t)));
    p.setPen(palette().text().color());
    p.drawText(QPointF(x + 22, baseline), label);
    x += 22 + metrics.horizontalAdvance(label) + 14;
  }
}

MarginsPanel::MarginsPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), headline_(new QLabel), plot_(new SlopePolarPlot) {
  auto* layout = new QVBoxLayout(this);
  headline_->setWordWrap(true);
  headline_->setToolTip(definitionTip(Term::TomMax));
  layout->addWidget(headline_);
  auto* form = new QFormLayout;
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  for (int k = 0; k < kMarginSentenceCount; ++k) {
    auto* quantity = new QLabel;
    auto* text = new QLabel;
    QFont bold = quantity->font();
    bold.setBold(true);
    quantity->setFont(bold);
    text->setWordWrap(true);
    text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(quantity, text);
    quantities_.push_back(quantity);
    texts_.push_back(text);
  }
  layout->addLayout(form);
  auto* caption = new QLabel(tr("Slope from flat ground that reaches each threshold, by heading:"));
  caption->setWordWrap(true);
  layout->addWidget(caption);
  layout->addWidget(plot_, 1);
  redraw_.setSingleShot(true);
  redraw_.setInterval(kChartRedrawIntervalMs);
  connect(&redraw_, &QTimer::timeout, this, &MarginsPanel::refresh);
  connect(document_, &StudioDocument::evaluated, this, [this] {
    if (!redraw_.isActive()) redraw_.start();
  });
  connect(document_, &StudioDocument::robotChanged, this, &MarginsPanel::rebuild);
  rebuild();
}

MarginsPanel::~MarginsPanel() = default;

void MarginsPanel::rebuild() {
  workspace_.reset();
  if (document_->hasRobot())
    workspace_ =
        std::make_unique<MarginWorkspace>(makeMarginWorkspace(document_->model(), options_));
  refresh();
}

void MarginsPanel::refresh() {
  redraw_.stop();
  if (!workspace_) {
    headline_->setText(tr("No robot open."));
    for (QLabel* label : quantities_) label->clear();
    for (QLabel* label : texts_) label->clear();
    return;
  }
  const Model& model = document_->model();
  const State& state = document_->state();
  const Margins& margins =
      computeMargins(model, document_->parameters(), state, options_, *workspace_);
  headline_->setText(QString::fromStdString(marginsHeadline(model, margins)));
  const std::vector<MarginSentence> sentences = marginSentences(model, state, options_, margins);
  for (std::size_t k = 0; k < sentences.size() && k < quantities_.size(); ++k) {
    quantities_[k]->setText(QString::fromStdString(sentences[k].quantity));
    texts_[k]->setText(QString::fromStdString(sentences[k].text));
    texts_[k]->setStyleSheet(sentences[k].passed ? "color: #b00000" : "");
    const QString tip = definitionTip(sentences[k].term);
    quantities_[k]->setToolTip(tip);
    texts_[k]->setToolTip(tip);
  }
  plot_->show(margins, state.heading);
}

QStringList MarginsPanel::lines() const {
  QStringList lines{headline_->text()};
  for (std::size_t k = 0; k < texts_.size(); ++k)
    lines << quantities_[k]->text() + ": " + texts_[k]->text();
  return lines;
}

}  // namespace tipover::studio
