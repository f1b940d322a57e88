#include "tipover/widgets/result_views.hpp"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCursor>
#include <QHeaderView>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QPainterPath>
#include <QStackedBarSeries>
#include <QTableView>
#include <QToolTip>
#include <QVBarModelMapper>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "tipover/widgets/chart_axes.hpp"
#include "tipover/widgets/legend_line.hpp"
#include "tipover/widgets/panels.hpp"
#include "tipover/widgets/report_models.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

QColor toQColor(const Color& c) { return QColor::fromRgbF(c[0], c[1], c[2], c[3]); }

QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }

// What each bar colour means, in words, with the margins' values.
QString legendInWords(const TipOverMargins& margins) {
  const auto swatch = [](AxisState state) {
    return QStringLiteral("<span style=\"color:%1\">■</span>")
        .arg(toQColor(axisColor(state)).name());
  };
  return QObject::tr(
             "%1 green: beyond TOM_2 (%4 N·m), no action<br>%2 amber: avoidance acts<br>%3 "
             "red: past TOM_1 (%5 N·m), stop")
      .arg(swatch(AxisState::Safe), swatch(AxisState::TriggerBand), swatch(AxisState::PastTom1))
      .arg(margins.tom2)
      .arg(margins.tom1);
}
const QColor kComColor(30, 30, 38);
const QColor kZmpColor(217, 38, 191);
const QColor kCentroidColor(64, 115, 217);

}  // namespace

QTableView* makeReadOnlyTable(QAbstractItemModel* model) {
  auto* table = new QTableView;
  table->setModel(model);
  table->verticalHeader()->setVisible(false);
  table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  table->setWordWrap(false);
  return table;
}

// ---- PolygonView ----

PolygonView::PolygonView(StudioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setMinimumSize(220, 200);
  setToolTip(tr(
      "The support polygon from above (front up, left to the left). Each axis shows its tip-over "
      "moment "
      "TOM in N·m: negative is the margin, positive means tipping. Contacts show their normal "
      "force; "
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

QRectF PolygonView::placedBox(const QString& text, const QFont& font, const QPointF& anchor,
                              const QPointF& away, double gap) const {
  // Just clear of the anchor along `away` (unit, widget pixels), then kept inside the view.
  const QRectF size =
      QFontMetricsF(font).boundingRect(QRectF(0, 0, 400, 400), Qt::AlignCenter, text);
  const double w = size.width() + 6, h = size.height() + 2;
  const double reach = std::abs(away.x()) * 0.5 * w + std::abs(away.y()) * 0.5 * h + gap;
  QRectF box(0, 0, w, h);
  box.moveCenter(anchor + reach * away);
  box.moveLeft(std::clamp(box.left(), 1.0, std::max(1.0, width() - w - 1)));
  box.moveTop(std::clamp(box.top(), 1.0, std::max(1.0, height() - h - 1)));
  return box;
}

std::vector<PolygonView::Label> PolygonView::labels() const {
  std::vector<Label> placed;
  if (!document_->hasRobot()) return placed;
  const Model& model = document_->model();
  const Report& report = document_->report();
  const Scene& scene = document_->scene();
  const int n = model.axisCount();
  QFont bold = font();
  bold.setBold(true);
  // Each axis's name and TOM first: they matter most.
  for (int i = 0; i < n && i < static_cast<int>(scene.axisColors.size()); ++i) {
    const QPointF middle =
        0.5 * (toWidget(model.polygon()[i]) + toWidget(model.polygon()[(i + 1) % n]));
    const Vec2 outward(model.axisDirections()[i].y(), -model.axisDirections()[i].x());
    const QString text = QString::fromStdString(model.axisName(i)) + "\n" + axisLabels_.value(i);
    placed.push_back({placedBox(text, bold, middle, QPointF(-outward.y(), -outward.x()), 8), text,
                      toQColor(scene.axisColors[i]).darker(140), true});
  }
  // Then the contacts' forces, each left out where it would cover an axis label.
  const std::size_t axisLabels = placed.size();
  for (int i = 0; i < n && i < static_cast<int>(report.supportForces.size()); ++i) {
    const QPointF at = toWidget(model.polygon()[i]);
    const QPointF away = at - toWidget({0, 0});
    const double length = std::hypot(away.x(), away.y());
    const QString text = tr("%1 N").arg(number(report.supportForces[i], 0));
    const QRectF box = placedBox(text, font(), at, length > 1 ? away / length : QPointF(), 4);
    const bool free = std::none_of(placed.begin(), placed.begin() + axisLabels,
                                   [&box](const Label& l) { return l.box.intersects(box); });
    if (free) placed.push_back({box, text, QColor(40, 40, 50), false});
  }
  return placed;
}

QList<QRectF> PolygonView::labelBoxes() const {
  QList<QRectF> boxes;
  for (const Label& label : labels()) boxes << label.box;
  return boxes;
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

  // The polygon, each axis in its state's colour, the contacts (red: lifting).
  QPolygonF outline;
  for (const Vec2& v : model.polygon()) outline << toWidget(v);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(64, 115, 217, 40));
  painter.drawPolygon(outline);
  for (int i = 0; i < n && i < static_cast<int>(scene.axisColors.size()); ++i) {
    painter.setPen(QPen(toQColor(scene.axisColors[i]), 5, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(outline[i], outline[(i + 1) % n]);
  }
  for (int i = 0; i < n; ++i) {
    const bool lifting =
        i < static_cast<int>(report.supportForces.size()) && report.supportForces[i] < 0;
    painter.setPen(QPen(QColor(30, 30, 35), 1.5));
    painter.setBrush(lifting ? toneColor(Tone::Bad) : QColor(60, 60, 70));
    painter.drawEllipse(outline[i], 5, 5);
  }

  // Centroid, COM plumb-line foot and ZMP.
  const QPointF centroid = toWidget(model.polygonCentroid());
  painter.setPen(QPen(kCentroidColor, 1.5));
  painter.drawLine(centroid + QPointF(-6, 0), centroid + QPointF(6, 0));
  painter.drawLine(centroid + QPointF(0, -6), centroid + QPointF(0, 6));
  const Pose mInWorld = vehicleInWorld(document_->state().slope, document_->state().heading);
  const Vec3 comFoot = mInWorld.inverse().apply(scene.comOnGround.cast<double>());
  painter.setPen(Qt::NoPen);
  painter.setBrush(kComColor);
  painter.drawEllipse(toWidget(comFoot.head<2>()), 6, 6);
  painter.setBrush(kZmpColor);
  painter.drawEllipse(toWidget(report.zmp), 6, 6);

  // The labels last, on light plates: a disc under one never hides its number.
  QFont bold = font();
  bold.setBold(true);
  for (const Label& label : labels()) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(250, 250, 252, 200));
    painter.drawRoundedRect(label.box, 3, 3);
    painter.setFont(label.bold ? bold : font());
    painter.setPen(label.color);
    painter.drawText(label.box, Qt::AlignCenter, label.text);
  }
  painter.setFont(font());
  paintLegend(painter, report);
}

void PolygonView::paintLegend(QPainter& painter, const Report& report) const {
  // Each bullet in the colour of what it names.
  const QFontMetricsF metrics(font());
  LegendLine legend(painter, QPointF(6, height() - 4 - metrics.descent()));
  legend.add(tr("●"), kComColor, tr("COM foot"));
  legend.add(tr("●"), kZmpColor,
             tr("ZMP (%1, %2) m").arg(number(report.zmp.x(), 3), number(report.zmp.y(), 3)));
  legend.add(tr("+"), kCentroidColor, tr("centroid"));
}

// ---- TomBarsChart ----

TomBarsChart::TomBarsChart(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      view_(new QChartView(new QChart)),  // a view made without a chart leaks its own
      document_(document),
      bars_(new QStackedBarSeries),
      tom1Line_(new QLineSeries),
      tom2Line_(new QLineSeries),
      categories_(new QBarCategoryAxis),
      lineX_(new QValueAxis),
      valueAxis_(new QValueAxis),
      axes_(new AxesModel(document, this)),
      table_(makeReadOnlyTable(axes_)),
      legend_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_, 1);
  // A line per colour, not wrapped: a layout's minimum does not see a wrapped label's height
  // at its width, and a dock given less lays the words over the chart's legend.
  legend_->setToolTip(marginsExplanation());
  layout->addWidget(legend_);
  layout->addWidget(table_);
  for (int column = AxesModel::TomSafe; column <= AxesModel::TomPastTom1; ++column)
    table_->hideColumn(column);
  // As tall as its rows: the chart takes the rest.
  table_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 4);
  const auto fitRows = [this] {
    table_->setFixedHeight(table_->horizontalHeader()->sizeHint().height() +
                           axes_->rowCount() * table_->verticalHeader()->defaultSectionSize() +
                           2 * table_->frameWidth());
  };
  connect(axes_, &QAbstractItemModel::modelReset, this, fitRows);
  fitRows();
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setToolTip(tr("Tip-over moment about each axis of the support polygon, N·m; negative "
                       "is the margin. The dashed lines are TOM_1 and TOM_2. ") +
                    marginsExplanation());
  QChart* chart = view_->chart();
  chart->setTitle(tr("Tip-over moment per axis (N·m)"));
  chart->setMargins(QMargins(4, 4, 4, 4));
  // One bar set per axis state, each a column of the axes model; the mapper makes the sets.
  connect(bars_, &QAbstractBarSeries::barsetsAdded, this, &TomBarsChart::styleBarSets);
  auto* mapper = new QVBarModelMapper(this);
  mapper->setFirstBarSetColumn(AxesModel::TomSafe);
  mapper->setLastBarSetColumn(AxesModel::TomPastTom1);
  mapper->setSeries(bars_);
  mapper->setModel(axes_);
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
  bars_->attachAxis(categories_);
  bars_->attachAxis(valueAxis_);
  for (QLineSeries* line : {tom1Line_, tom2Line_}) {
    line->attachAxis(lineX_);
    line->attachAxis(valueAxis_);
    connect(line, &QLineSeries::hovered, this, [this, line](const QPointF&, bool over) {
      if (over) explainMargin(line);
    });
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  view_->setMinimumSize(300, 190);
  showTipsOnHover();

  // At once, not on a timer: the bars move in the frame the polygon and the 3D view move in.
  connect(document_, &StudioDocument::evaluated, this, &TomBarsChart::refreshNow);
  connect(document_, &StudioDocument::robotChanged, this, &TomBarsChart::refreshNow);
}

QChart* TomBarsChart::chart() const { return view_->chart(); }

void TomBarsChart::setAxesTableVisible(bool visible) { table_->setVisible(visible); }

void TomBarsChart::showTipsOnHover() {
  const auto show = [](bool over, const QString& text) {
    if (over)
      QToolTip::showText(QCursor::pos(), text);
    else
      QToolTip::hideText();
  };
  connect(bars_, &QAbstractBarSeries::hovered, this, [this, show](bool over, int axis) {
    const QString name = categories_->categories().value(axis);
    show(over,
         tr("%1: TOM = %2 N·m\n").arg(name, number(barValue(axis), 1)) + definitionTip(Term::Tom));
  });
}

void TomBarsChart::explainMargin(const QLineSeries* line) {
  const TipOverMargins& margins = document_->parameters().margins;
  QToolTip::showText(
      QCursor::pos(),
      (line == tom1Line_
           ? tr("TOM_1 = %1 N·m: past it Algorithm 1 stops the robot (red).").arg(margins.tom1)
           : tr("TOM_2 = %1 N·m: from it up to TOM_1 the avoidance acts (amber); "
                "below it the task goes on (green).")
                 .arg(margins.tom2)) +
          "\n" + definitionTip(line == tom1Line_ ? Term::Tom1 : Term::Tom2),
      view_);
}

void TomBarsChart::styleBarSets() {
  const QList<QBarSet*> sets = bars_->barSets();
  for (int k = 0; k < static_cast<int>(sets.size()); ++k) {
    const QColor color = toQColor(axisColor(static_cast<AxisState>(k)));
    sets[k]->setColor(color);
    sets[k]->setBorderColor(color.darker(130));
    sets[k]->setLabelColor(Qt::black);
  }
}

void TomBarsChart::refreshNow() {
  if (!document_->hasRobot()) return;
  const TipOverMargins& margins = document_->parameters().margins;
  const int n = axes_->rowCount();
  QStringList names;
  double low = margins.tom2;
  double high = std::max(0.0, margins.tom1);
  for (int i = 0; i < n; ++i) {
    names << axes_->index(i, AxesModel::Axis).data().toString();
    const double tom = axes_->index(i, AxesModel::Tom).data(kValueRole).toDouble();
    low = std::min(low, tom);
    high = std::max(high, tom);
  }
  if (categories_->categories() != names) {
    categories_->clear();
    categories_->append(names);
  }
  lineX_->setRange(-0.5, n - 0.5);
  // The colours are said in words under the chart; its legend keeps only the two margins,
  // whose values would be elided among five entries on a laptop screen.
  for (QLegendMarker* marker : view_->chart()->legend()->markers(bars_)) marker->setVisible(false);
  tom1Line_->setName(tr("TOM_1 = %1 N·m").arg(margins.tom1));
  tom2Line_->setName(tr("TOM_2 = %1 N·m").arg(margins.tom2));
  legend_->setText(legendInWords(margins));
  tom1Line_->replace({QPointF(-0.5, margins.tom1), QPointF(n - 0.5, margins.tom1)});
  tom2Line_->replace({QPointF(-0.5, margins.tom2), QPointF(n - 0.5, margins.tom2)});
  setNiceRange(valueAxis_, low, high);
}

double TomBarsChart::barValue(int axis) const {
  double sum = 0.0;
  for (QBarSet* set : bars_->barSets()) sum += set->at(axis);
  return sum;
}

AxisState TomBarsChart::barState(int axis) const {
  const QList<QBarSet*> sets = bars_->barSets();
  for (int k = 0; k < static_cast<int>(sets.size()); ++k) {
    if (sets[k]->at(axis) != 0.0) return static_cast<AxisState>(k);
  }
  return AxisState::Safe;
}

// ---- CriteriaPanel ----

CriteriaPanel::CriteriaPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent), table_(makeReadOnlyTable(new CriteriaModel(document, this))) {
  table_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(table_);
  table_->setToolTip(
      tr("The same loads judged by five criteria; each verdict is the sign of the core's number."));
}

}  // namespace tipover::studio
