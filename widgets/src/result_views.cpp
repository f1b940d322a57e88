#include "tipover/widgets/result_views.hpp"

#include "tipover/widgets/studio_document.hpp"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QStackedBarSeries>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace tipover::studio {

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

QColor toQColor(const Color& c) { return QColor::fromRgbF(c[0], c[1], c[2], c[3]); }



QTableWidgetItem* item(const QString& text, const QString& tip = {}) {
  auto* cell = new QTableWidgetItem(text);
  cell->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  if (!tip.isEmpty()) cell->setToolTip(tip);
  return cell;
}

QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }

const QColor kGood(20, 130, 50);
const QColor kWarn(190, 120, 0);
const QColor kBad(200, 30, 30);

QColor statusColor(TipOverStatus status) {
  switch (status) {
    case TipOverStatus::Safe: return kGood;
    case TipOverStatus::Avoiding: return kWarn;
    case TipOverStatus::Stop: return kBad;
  }
  return Qt::black;
}

QTableWidget* makeTable(const QStringList& headers) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()));
  table->setHorizontalHeaderLabels(headers);
  table->verticalHeader()->setVisible(false);
  table->horizontalHeader()->setStretchLastSection(true);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  table->setWordWrap(false);
  return table;
}

}  // namespace

// ---- PolygonView ----

PolygonView::PolygonView(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  setMinimumSize(220, 200);
  setToolTip(tr("The support polygon from above (front up, left to the left). Each axis shows its tip-over moment "
                "TOM in N·m: negative is the margin, positive means tipping. Contacts show their normal force; "
                "the dark disc is the COM's plumb-line foot, the magenta disc the zero moment point (ZMP)."));
  connect(document_, &StudioDocument::evaluated, this, &PolygonView::refresh);
}

void PolygonView::refresh() {
  axisLabels_.clear();
  if (document_->hasRobot()) {
    const Report& report = document_->report();
    const int n = document_->model().axisCount();
    for (int i = 0; i < n && i < static_cast<int>(report.tom.size()); ++i) {
      axisLabels_ << tr("%1 N·m").arg(number(report.tom[i], 1));
    }
  }
  update();
}

QPointF PolygonView::toWidget(const Vec2& p) const {
  if (!document_->hasRobot()) return {};
  const auto& polygon = document_->model().polygon();
  double extent = 0.1;
  for (const Vec2& v : polygon) extent = std::max({extent, std::abs(v.x()), std::abs(v.y())});
  const double scale = 0.29 * std::min(width(), height() - 24) / extent;  // pixels per metre
  return {0.5 * width() - scale * p.y(), 0.5 * (height() - 24) - scale * p.x()};
}

void PolygonView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), QColor(250, 250, 252));
  if (!document_->hasRobot()) return;
  const Model& model = document_->model();
  const Report& report = document_->report();
  const Scene& scene = document_->scene();
  const int n = model.axisCount();

  // Frame M's axes through O_M.
  painter.setPen(QPen(QColor(180, 180, 190), 1, Qt::DashLine));
  painter.drawLine(toWidget({-10, 0}), toWidget({10, 0}));
  painter.drawLine(toWidget({0, -10}), toWidget({0, 10}));
  painter.setPen(QColor(120, 120, 130));
  painter.drawText(toWidget({0.0, 0.0}) + QPointF(4, -4), tr("O_M"));
  painter.drawText(QRectF(6, 2, width() - 12, 16), Qt::AlignLeft, tr("↑ front"));

  // The polygon, then each axis in its state's colour with its TOM.
  QPolygonF outline;
  for (const Vec2& v : model.polygon()) outline << toWidget(v);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(64, 115, 217, 40));
  painter.drawPolygon(outline);
  QFont bold = painter.font();
  bold.setBold(true);
  for (int i = 0; i < n && i < static_cast<int>(scene.axisColors.size()); ++i) {
    const QPointF a = outline[i];
    const QPointF b = outline[(i + 1) % n];
    const QColor color = toQColor(scene.axisColors[i]);
    painter.setPen(QPen(color, 5, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(a, b);
    const Vec2 outward(model.axisDirections()[i].y(), -model.axisDirections()[i].x());
    const QPointF labelAt = 0.5 * (a + b) + 26.0 * QPointF(-outward.y(), -outward.x());
    const QString text = QString::fromStdString(model.axisName(i)) + "\n" + axisLabels_.value(i);
    QRectF box(labelAt - QPointF(48, 17), QSizeF(96, 34));
    painter.setFont(bold);
    painter.setPen(color.darker(140));
    painter.drawText(box, Qt::AlignCenter, text);
  }
  painter.setFont(font());

  // Contacts with their normal forces.
  for (int i = 0; i < n; ++i) {
    const QPointF at = outline[i];
    const double force = i < static_cast<int>(report.supportForces.size()) ? report.supportForces[i] : 0.0;
    painter.setPen(QPen(QColor(30, 30, 35), 1.5));
    painter.setBrush(force < 0 ? kBad : QColor(60, 60, 70));
    painter.drawEllipse(at, 5, 5);
    const QPointF away = at - toWidget({0, 0});
    const double length = std::hypot(away.x(), away.y());
    const QPointF textAt = at + (length > 1 ? 16.0 / length * away : QPointF());
    painter.setPen(QColor(40, 40, 50));
    painter.drawText(QRectF(textAt - QPointF(40, 9), QSizeF(80, 18)), Qt::AlignCenter,
                     tr("%1 N").arg(number(force, 0)));
  }

  // Centroid, COM plumb-line foot and ZMP.
  const QPointF centroid = toWidget(model.polygonCentroid());
  painter.setPen(QPen(QColor(64, 115, 217), 1.5));
  painter.drawLine(centroid + QPointF(-6, 0), centroid + QPointF(6, 0));
  painter.drawLine(centroid + QPointF(0, -6), centroid + QPointF(0, 6));
  const Pose mInWorld = vehicleInWorld(document_->state().slope, document_->state().heading);
  const Vec3 comFoot = mInWorld.inverse().apply(scene.comOnGround.cast<double>());
  const QPointF com = toWidget(comFoot.head<2>());
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(30, 30, 38));
  painter.drawEllipse(com, 6, 6);
  const QPointF zmp = toWidget(report.zmp);
  painter.setBrush(QColor(217, 38, 191));
  painter.drawEllipse(zmp, 6, 6);

  painter.setPen(QColor(40, 40, 50));
  painter.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft,
                   tr("● COM foot   ● ZMP (%1, %2) m   + centroid")
                       .arg(number(report.zmp.x(), 3), number(report.zmp.y(), 3)));
}

// ---- TomBarsChart ----

TomBarsChart::TomBarsChart(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      view_(new QChartView),
      document_(document),
      bars_(new QStackedBarSeries),
      tom1Line_(new QLineSeries),
      tom2Line_(new QLineSeries),
      categories_(new QBarCategoryAxis),
      lineX_(new QValueAxis),
      valueAxis_(new QValueAxis) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setToolTip(tr("Tip-over moment about each axis of the support polygon, N·m. Negative is the margin; "
                       "Algorithm 1 avoids between TOM_2 and TOM_1 (amber) and stops past TOM_1 (red)."));
  auto* chart = new QChart;
  chart->setTitle(tr("Tip-over moment per axis (N·m)"));
  chart->setMargins(QMargins(4, 4, 4, 4));
  const std::array<AxisState, 3> states{AxisState::Safe, AxisState::TriggerBand, AxisState::PastTom1};
  const std::array<QString, 3> names{tr("safe"), tr("avoid"), tr("stop")};
  for (int k = 0; k < 3; ++k) {
    sets_[k] = new QBarSet(names[k]);
    sets_[k]->setColor(toQColor(axisColor(states[k])));
    sets_[k]->setBorderColor(toQColor(axisColor(states[k])).darker(130));
    sets_[k]->setLabelColor(Qt::black);
    bars_->append(sets_[k]);
  }
  bars_->setLabelsVisible(true);
  bars_->setLabelsFormat("@value");
  bars_->setLabelsPrecision(4);
  bars_->setLabelsPosition(QAbstractBarSeries::LabelsInsideBase);
  chart->addSeries(bars_);
  tom1Line_->setName(tr("TOM_1"));
  tom2Line_->setName(tr("TOM_2"));
  tom1Line_->setPen(QPen(QColor(200, 30, 30), 2, Qt::DashLine));
  tom2Line_->setPen(QPen(QColor(190, 120, 0), 2, Qt::DashLine));
  chart->addSeries(tom1Line_);
  chart->addSeries(tom2Line_);
  chart->addAxis(categories_, Qt::AlignBottom);
  chart->addAxis(valueAxis_, Qt::AlignLeft);
  chart->addAxis(lineX_, Qt::AlignTop);
  lineX_->setVisible(false);
  valueAxis_->setTitleText(tr("TOM (N·m)"));
  valueAxis_->setLabelFormat("%.0f");
  bars_->attachAxis(categories_);
  bars_->attachAxis(valueAxis_);
  for (QLineSeries* line : {tom1Line_, tom2Line_}) {
    line->attachAxis(lineX_);
    line->attachAxis(valueAxis_);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  view_->setChart(chart);
  view_->setMinimumSize(300, 220);

  redraw_.setSingleShot(true);
  redraw_.setInterval(kChartRedrawIntervalMs);
  connect(&redraw_, &QTimer::timeout, this, &TomBarsChart::refreshNow);
  connect(document_, &StudioDocument::evaluated, this, [this] {
    if (!redraw_.isActive()) redraw_.start();
  });
  connect(document_, &StudioDocument::robotChanged, this, &TomBarsChart::refreshNow);
}

QChart* TomBarsChart::chart() const { return view_->chart(); }

void TomBarsChart::refreshNow() {
  redraw_.stop();
  if (!document_->hasRobot()) return;
  const Model& model = document_->model();
  const TipOverMargins& margins = document_->parameters().margins;
  const Report& report = document_->report();
  const int n = static_cast<int>(report.tom.size());

  QStringList names;
  for (int i = 0; i < n; ++i) names << QString::fromStdString(model.axisName(i));
  if (categories_->categories() != names) {
    categories_->clear();
    categories_->append(names);
  }
  // One bar per axis in the set of its state; the other sets carry 0 there.
  for (int k = 0; k < 3; ++k) {
    QList<qreal> values(n, 0.0);
    for (int i = 0; i < n; ++i) {
      if (static_cast<int>(marginBand(report.tom[i], margins)) == k) values[i] = report.tom[i];
    }
    if (sets_[k]->count() != n) {
      sets_[k]->remove(0, sets_[k]->count());
      sets_[k]->append(values);
    } else {
      for (int i = 0; i < n; ++i) sets_[k]->replace(i, values[i]);
    }
  }
  lineX_->setRange(-0.5, n - 0.5);
  tom1Line_->replace({QPointF(-0.5, margins.tom1), QPointF(n - 0.5, margins.tom1)});
  tom2Line_->replace({QPointF(-0.5, margins.tom2), QPointF(n - 0.5, margins.tom2)});
  double low = margins.tom2;
  double high = std::max(0.0, margins.tom1);
  for (double tom : report.tom) {
    low = std::min(low, tom);
    high = std::max(high, tom);
  }
  const double pad = 0.08 * (high - low) + 1.0;
  valueAxis_->setRange(low - pad, high + pad);
  valueAxis_->applyNiceNumbers();
}

double TomBarsChart::barValue(int axis) const {
  double sum = 0.0;
  for (QBarSet* set : sets_) sum += set->at(axis);
  return sum;
}

AxisState TomBarsChart::barState(int axis) const {
  for (int k = 0; k < 3; ++k) {
    if (sets_[k]->at(axis) != 0.0) return static_cast<AxisState>(k);
  }
  return AxisState::Safe;
}

// ---- CriteriaPanel ----

CriteriaPanel::CriteriaPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), table_(makeTable({tr("criterion"), tr("value"), tr("verdict")})) {
  table_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(table_);
  table_->setToolTip(tr("The same loads judged by five criteria; each verdict is the sign of the core's number."));
  connect(document_, &StudioDocument::evaluated, this, &CriteriaPanel::refresh);
}

void CriteriaPanel::refresh() {
  if (!document_->hasRobot()) return;
  const Report& r = document_->report();
  struct Row {
    QString name, value, verdict, tip;
    QColor color;
  };
  const auto minForce = std::min_element(r.supportForces.begin(), r.supportForces.end());
  const int lifting = static_cast<int>(std::count_if(r.supportForces.begin(), r.supportForces.end(), [](double f) { return f < 0; }));
  const auto& platformInertia = document_->model().platformInertiaAboutAxes();
  const bool vehicleHasInertia =
      std::any_of(platformInertia.begin(), platformInertia.end(), [](double i) { return i > 0; });
  const std::vector<Row> rows{
      {tr("TOM_max (ITOMSC)"), tr("%1 N·m on %2").arg(number(r.tomMax, 1), QString::fromStdString(document_->model().axisName(r.tomMaxAxis))),
       QString::fromUtf8(toString(r.status)),
       tr("Largest tip-over moment over the axes (Eqs. 30–31) and Algorithm 1's status: %1.").arg(QString::fromUtf8(toString(r.reason))),
       statusColor(r.status)},
      {tr("√σ (TOM transfer)"), tr("%1 N·m").arg(number(std::sqrt(r.sigma), 1)), tr("0 when balanced"),
       tr("Square root of σ = ½ Σ ΔTOM_i² (Eq. 35): how far the loads are shifted from the balanced configuration."),
       QColor(60, 60, 70)},
      {tr("ZMP margin"), tr("%1 m").arg(number(r.zmpMargin, 3)),
       r.zmpMargin > 0 ? tr("inside the polygon") : tr("outside: tipping"),
       tr("Smallest distance of the zero moment point from an axis, positive inside the support polygon."),
       r.zmpMargin > 0 ? kGood : kBad},
      {tr("Force-angle β"), tr("%1 N·rad").arg(number(r.forceAngleMeasure, 1)),
       r.forceAngleMeasure > 0 ? tr("stable") : tr("unstable"),
       tr("Papadopoulos–Rey force-angle measure: smallest angle between the net force and an axis's lever, times |f|."),
       r.forceAngleMeasure > 0 ? kGood : kBad},
      {tr("Moment-height α"), tr("%1 kg·m²·N·m").arg(number(r.momentHeightMeasure, 1)),
       !vehicleHasInertia        ? tr("undefined: massless platform")
       : r.momentHeightMeasure > 0 ? tr("stable")
                                   : tr("unstable"),
       tr("Moosavian–Alipour moment-height measure: restoring moment about each axis weighted by the vehicle's inertia about it."),
       !vehicleHasInertia ? QColor(60, 60, 70) : r.momentHeightMeasure > 0 ? kGood : kBad},
      {tr("Support forces (min)"),
       minForce == r.supportForces.end() ? QString("–") : tr("%1 N").arg(number(*minForce, 1)),
       lifting == 0 ? tr("all loaded") : tr("%1 lift(s)").arg(lifting),
       tr("Smallest normal force at a contact (least-norm distribution: a rigid chassis on equal springs)."),
       lifting == 0 ? kGood : kBad},
      {tr("Traction"), tr("%1 N of %2 N normal").arg(number(std::hypot(r.tractionForce.x(), r.tractionForce.y()), 1),
                                                      number(r.normalForce, 1)),
       r.tractionOk ? tr("enough grip") : tr("lacking: stop"),
       tr("In-plane force the wheels must transmit against what the ground's adhesion supplies (Algorithm 1, step 3)."),
       r.tractionOk ? kGood : kBad},
  };
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    table_->setItem(i, 0, item(rows[i].name, rows[i].tip));
    table_->setItem(i, 1, item(rows[i].value, rows[i].tip));
    QTableWidgetItem* verdict = item(rows[i].verdict, rows[i].tip);
    verdict->setForeground(rows[i].color);
    table_->setItem(i, 2, verdict);
  }
  table_->resizeColumnToContents(0);
  table_->resizeColumnToContents(1);
  table_->resizeRowsToContents();
}

// ---- AvoidancePanel ----

AvoidancePanel::AvoidancePanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      scheme_(new QComboBox),
      period_(new QDoubleSpinBox),
      status_(new QLabel),
      action_(new QLabel),
      reason_(new QLabel),
      table_(makeTable({tr("quantity"), tr("now"), tr("suggested / expected")})),
      autoAvoid_(new QPushButton(tr("Auto-avoid"))) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* form = new QFormLayout;
  scheme_->addItem(tr("1: hold the arm"), static_cast<int>(AvoidanceScheme::None));
  scheme_->addItem(tr("2: adjust the arm"), static_cast<int>(AvoidanceScheme::ArmAdjustment));
  scheme_->addItem(tr("3: arm, then platform"), static_cast<int>(AvoidanceScheme::ArmAndPlatform));
  scheme_->setCurrentIndex(2);
  scheme_->setToolTip(tr("The paper's schemes (Section V.A): which of the arm and the platform the avoidance may move."));
  period_->setRange(0.1, 100.0);
  period_->setDecimals(1);
  period_->setValue(1.0);
  period_->setSuffix(" ms");
  period_->setToolTip(tr("Δt: one control period; the suggestion is a change over this time."));
  form->addRow(tr("scheme"), scheme_);
  form->addRow(tr("period Δt"), period_);
  form->addRow(tr("status"), status_);
  form->addRow(tr("action"), action_);
  form->addRow(tr("reason"), reason_);
  reason_->setWordWrap(true);
  status_->setToolTip(tr("Algorithm 1's status: safe below TOM_2, avoiding between TOM_2 and TOM_1, stop past TOM_1 or without traction."));
  action_->setToolTip(tr("What the avoidance asks for this period."));
  layout->addLayout(form);
  layout->addWidget(table_);
  table_->setToolTip(tr("Suggested joint-rate changes Δq̇ (Eq. 36), platform velocity change Δξ, and σ, √σ and TOM_max now and one period later with the suggestion followed."));
  auto* buttons = new QHBoxLayout;
  auto* step = new QPushButton(tr("Apply one step"));
  step->setToolTip(tr("Follow the suggestion for one control period: the arm (or the platform) moves once."));
  autoAvoid_->setCheckable(true);
  autoAvoid_->setToolTip(tr("Run the avoidance live, in real time: every frame follows the suggestions for that frame's periods."));
  buttons->addWidget(step);
  buttons->addWidget(autoAvoid_);
  layout->addLayout(buttons);

  autoTimer_.setInterval(33);
  connect(&autoTimer_, &QTimer::timeout, this, [this] {
    const int periods = std::max(1, static_cast<int>(std::lround(autoTimer_.interval() / period_->value())));
    document_->applyAvoidance(periods);
  });
  connect(autoAvoid_, &QPushButton::toggled, this, [this](bool on) { on ? autoTimer_.start() : autoTimer_.stop(); });
  connect(step, &QPushButton::clicked, this, &AvoidancePanel::stepOnce);
  connect(scheme_, &QComboBox::currentIndexChanged, this, &AvoidancePanel::writeOptions);
  connect(period_, &QDoubleSpinBox::valueChanged, this, &AvoidancePanel::writeOptions);
  connect(document_, &StudioDocument::evaluated, this, &AvoidancePanel::refresh);
  writeOptions();
}

void AvoidancePanel::stepOnce() { document_->applyAvoidance(1); }

void AvoidancePanel::writeOptions() {
  Parameters parameters = document_->editedParameters();
  parameters.scheme = static_cast<AvoidanceScheme>(scheme_->currentData().toInt());
  parameters.period = period_->value() / 1000.0;
  document_->setParameters(parameters);
}

void AvoidancePanel::refresh() {
  if (!document_->hasRobot()) return;
  const Suggestion& s = document_->suggestion();
  const Model& model = document_->model();
  const State& state = document_->state();
  status_->setText(QString::fromUtf8(toString(s.status)));
  QPalette palette = status_->palette();
  palette.setColor(QPalette::WindowText, statusColor(s.status));
  status_->setPalette(palette);
  QFont bold = status_->font();
  bold.setBold(true);
  status_->setFont(bold);
  action_->setText(QString::fromUtf8(toString(s.action)));
  reason_->setText(QString::fromUtf8(toString(s.reason)));

  struct Row {
    QString name, now, next;
  };
  std::vector<Row> rows;
  rows.push_back({tr("σ (N²·m²)"), number(s.sigma, 0), number(s.expectedSigma, 0)});
  rows.push_back({tr("√σ (N·m)"), number(std::sqrt(s.sigma), 2), number(std::sqrt(std::max(0.0, s.expectedSigma)), 2)});
  rows.push_back({tr("TOM_max (N·m)"), number(s.tomMax, 2), number(s.expectedTomMax, 2)});
  for (int i = 0; i < model.jointCount(); ++i) {
    const bool revolute = model.joints()[i].type == JointType::Revolute;
    const double scale = revolute ? kDegreesPerRadian : 1000.0;
    const QString unit = revolute ? QStringLiteral("°/s") : QStringLiteral("mm/s");
    const double delta = i < s.jointRates.size() ? s.jointRates[i] : 0.0;
    rows.push_back({tr("q̇ %1 (%2)").arg(QString::fromStdString(model.joints()[i].name), unit), number(state.qd[i] * scale, 2),
                    tr("%1%2").arg(delta >= 0 ? "+" : "").arg(number(delta * scale, 3))});
  }
  const std::array<QString, 3> names{tr("v_x (m/s)"), tr("v_y (m/s)"), tr("ω_z (rad/s)")};
  for (int k = 0; k < 3; ++k) {
    const double delta = s.platformVelocityChange[k];
    rows.push_back({names[k], number(state.platform.velocity[k], 4), tr("%1%2").arg(delta >= 0 ? "+" : "").arg(number(delta, 5))});
  }
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    table_->setItem(i, 0, item(rows[i].name));
    table_->setItem(i, 1, item(rows[i].now));
    table_->setItem(i, 2, item(rows[i].next));
  }
  table_->resizeColumnsToContents();
}

}  // namespace tipover::studio
