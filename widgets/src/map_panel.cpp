#include "tipover/widgets/map_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "tipover/core/geometry.hpp"
#include "tipover/picture/map_picture.hpp"
#include "tipover/widgets/map_runner.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const QString kWhere = QStringLiteral("Map panel");

// The range a parameter's axis starts with, in its unit (docs/map-spec.md).
MapAxisRequest defaultRange(const std::string& parameter, const Model* model, int joint) {
  if (parameter == "joint" && model != nullptr && joint >= 0) {
    const ArmJoint& j = model->joints()[static_cast<std::size_t>(joint)];
    const bool revolute = j.type == JointType::Revolute;
    const double limit = revolute ? 180.0 : 1.0;
    const double scale = revolute ? degrees(1.0) : 1.0;
    return {parameter, j.name, std::max(-limit, j.lowerLimit * scale),
            std::min(limit, j.upperLimit * scale), 37};
  }
  if (parameter == "tool_x" || parameter == "tool_y") return {parameter, "", -0.8, 0.8, 33};
  if (parameter == "tool_z") return {parameter, "", 0.0, 1.2, 25};
  if (parameter == "payload_mass") return {parameter, "", 0.0, 30.0, 31};
  if (parameter == "slope") return {parameter, "", 0.0, 30.0, 31};
  if (parameter == "heading") return {parameter, "", 0.0, 350.0, 36};
  if (parameter == "acceleration" || parameter == "lateral_acceleration")
    return {parameter, "", -3.0, 3.0, 25};
  return {parameter, "", -1.0, 1.0, 21};  // speed, yaw rate
}

QDoubleSpinBox* valueBox() {
  auto* box = new QDoubleSpinBox;
  box->setRange(-1e4, 1e4);
  box->setDecimals(3);
  return box;
}

SweepResult blankResult(const Model& model, const MapSpec& spec) {
  SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec.sweep));
  std::fill(result.tomMax.begin(), result.tomMax.end(), kNaN);
  return result;
}

}  // namespace

MapPanel::MapPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      runner_(new MapRunner(this)),
      workspaceRunner_(new MapRunner(this)),
      computeButton_(new QPushButton(tr("Compute"))),
      cancelButton_(new QPushButton(tr("Cancel"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      view_(new HeatMapView) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildAxis(0));
  layout->addWidget(buildAxis(1));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(computeButton_);
  buttons->addWidget(cancelButton_);
  buttons->addWidget(progress_, 1);
  layout->addLayout(buttons);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addWidget(view_, 1);
  layout->addWidget(buildWorkspace());
  cancelButton_->setEnabled(false);
  connect(computeButton_, &QPushButton::clicked, this, &MapPanel::compute);
  connect(cancelButton_, &QPushButton::clicked, this, &MapPanel::cancel);
  connect(view_, &HeatMapView::cellClicked, this, &MapPanel::jumpTo);
  connect(runner_, &MapRunner::blockDone, this,
          [this](std::shared_ptr<const SweepResult> block) { onBlock(*block); });
  connect(runner_, &MapRunner::progressed, this, [this](long done, long total) {
    progress_->setMaximum(static_cast<int>(total));
    progress_->setValue(static_cast<int>(done));
  });
  connect(runner_, &MapRunner::finished, this, [this](double milliseconds) {
    status_->setText(tr("%1 cells in %2 s. Click a cell to go to its state.")
                         .arg(cellsDone_)
                         .arg(milliseconds / 1000.0, 0, 'f', 2));
    computeButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    emit mapFinished();
  });
  connect(runner_, &MapRunner::failed, this, [this](const QString& problem) {
    status_->setText(problem);
    computeButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
  });
  connect(document_, &StudioDocument::evaluated, this, &MapPanel::markState);
  connect(document_, &StudioDocument::robotChanged, this, &MapPanel::robotChanged);
  robotChanged();
}

MapPanel::~MapPanel() = default;

QWidget* MapPanel::buildAxis(int a) {
  // Two lines, what is swept and over which values, so that the panel fits a narrow column.
  auto* row = new QWidget;
  auto* lines = new QVBoxLayout(row);
  lines->setContentsMargins(0, 0, 0, 0);
  auto* layout = new QHBoxLayout;
  auto* range = new QHBoxLayout;
  lines->addLayout(layout);
  lines->addLayout(range);
  MapAxisEditor& e = axes_[a];
  e.parameter = new QComboBox;
  if (a == 1) e.parameter->addItem(tr("(none)"), QString());
  for (const MapParameterInfo& info : mapParameters())
    e.parameter->addItem(
        QString::fromStdString(info.name == "joint" ? "joint position" : info.label) + " (" +
            QString::fromStdString(info.unit) + ")",
        QString::fromStdString(info.name));
  e.joint = new QComboBox;
  e.from = valueBox();
  e.to = valueBox();
  for (QDoubleSpinBox* box : {e.from, e.to}) box->setMinimumWidth(64);  // narrower than ±10000.000
  e.count = new QSpinBox;
  e.count->setRange(2, 1000);
  layout->addWidget(new QLabel(a == 0 ? tr("x:") : tr("y:")));
  layout->addWidget(e.parameter, 1);
  layout->addWidget(e.joint);
  range->addSpacing(16);
  range->addWidget(new QLabel(tr("from")));
  range->addWidget(e.from, 1);
  range->addWidget(new QLabel(tr("to")));
  range->addWidget(e.to, 1);
  range->addWidget(new QLabel(tr("cells")));
  range->addWidget(e.count);
  connect(e.parameter, &QComboBox::currentIndexChanged, this, [this, a] { parameterChanged(a); });
  connect(e.joint, &QComboBox::currentIndexChanged, this, [this, a] { parameterChanged(a); });
  return row;
}

QWidget* MapPanel::buildWorkspace() {
  auto* group = new QGroupBox(tr("Workspace map on the ground"));
  group->setToolTip(
      tr("Where can it hold the payload? TOM_max over the tool's positions at one "
         "height, drawn on the ground of the 3D view."));
  auto* form = new QFormLayout(group);
  groundHeight_ = valueBox();
  groundHeight_->setSuffix(" m");
  groundHeight_->setValue(0.7);
  groundHeight_->setToolTip(tr("The tool's height z in frame R"));
  groundPayload_ = valueBox();
  groundPayload_->setRange(0.0, 1e4);
  groundPayload_->setSuffix(" kg");
  groundPayload_->setValue(10.0);
  groundCount_ = new QSpinBox;
  groundCount_->setRange(2, 400);
  groundCount_->setValue(60);
  groundShown_ = new QCheckBox(tr("Show on the ground"));
  groundShown_->setChecked(true);
  groundStatus_ = new QLabel;
  groundStatus_->setWordWrap(true);
  auto* button = new QPushButton(tr("Compute workspace map"));
  form->addRow(tr("Tool height"), groundHeight_);
  form->addRow(tr("Payload"), groundPayload_);
  form->addRow(tr("Cells per side"), groundCount_);
  form->addRow(button, groundShown_);
  form->addRow(groundStatus_);
  connect(button, &QPushButton::clicked, this, [this] {
    computeWorkspaceMap(groundHeight_->value(), groundPayload_->value(), groundCount_->value());
  });
  connect(groundShown_, &QCheckBox::toggled, this, &MapPanel::showWorkspace);
  connect(workspaceRunner_, &MapRunner::blockDone, this,
          [this](std::shared_ptr<const SweepResult> block) { onWorkspaceBlock(*block); });
  connect(workspaceRunner_, &MapRunner::finished, this, [this](double milliseconds) {
    groundStatus_->setText(tr("%1 tool positions in %2 s; grey: out of reach.")
                               .arg(workspaceTomMax_.size())
                               .arg(milliseconds / 1000.0, 0, 'f', 2));
    emit workspaceMapFinished();
  });
  connect(workspaceRunner_, &MapRunner::failed, groundStatus_, &QLabel::setText);
  return group;
}

void MapPanel::robotChanged() {
  runner_->cancel();
  workspaceRunner_->cancel();
  spec_.reset();
  workspaceSpec_.reset();
  workspaceTomMax_.clear();
  view_->clear();
  for (MapAxisEditor& e : axes_) {
    const QSignalBlocker blocker(e.joint);
    e.joint->clear();
    if (document_->hasRobot())
      for (const ArmJoint& joint : document_->model().joints())
        e.joint->addItem(QString::fromStdString(joint.name));
  }
  if (axes_[0].parameter->currentIndex() < 0) return;
  setAxis(0, defaultRange("payload_mass", nullptr, -1));
  setAxis(1, defaultRange("slope", nullptr, -1));
}

void MapPanel::parameterChanged(int a) {
  MapAxisEditor& e = axes_[a];
  const std::string parameter = e.parameter->currentData().toString().toStdString();
  e.joint->setVisible(parameter == "joint");
  for (QWidget* w : std::initializer_list<QWidget*>{e.from, e.to, e.count})
    w->setEnabled(!parameter.empty());
  if (parameter.empty()) return;
  const MapAxisRequest range = defaultRange(
      parameter, document_->hasRobot() ? &document_->model() : nullptr, e.joint->currentIndex());
  e.from->setValue(range.from);
  e.to->setValue(range.to);
  e.count->setValue(range.count);
}

void MapPanel::setAxis(int a, const MapAxisRequest& request) {
  MapAxisEditor& e = axes_[a];
  e.parameter->setCurrentIndex(e.parameter->findData(QString::fromStdString(request.parameter)));
  if (!request.joint.empty()) e.joint->setCurrentText(QString::fromStdString(request.joint));
  e.from->setValue(request.from);
  e.to->setValue(request.to);
  e.count->setValue(request.count);
}

std::vector<MapAxisRequest> MapPanel::requests() const {
  std::vector<MapAxisRequest> requests;
  for (const MapAxisEditor& e : axes_) {
    const std::string parameter = e.parameter->currentData().toString().toStdString();
    if (parameter.empty()) continue;
    requests.push_back({parameter, parameter == "joint" ? e.joint->currentText().toStdString() : "",
                        e.from->value(), e.to->value(), e.count->value()});
  }
  return requests;
}

void MapPanel::compute() {
  if (!document_->hasRobot()) return;
  const Model& model = document_->model();
  try {
    spec_ = mapSpecFor(model, document_->parameters(), model.name(), requests(), document_->state(),
                       kWhere.toStdString());
  } catch (const std::exception& error) {
    spec_.reset();
    view_->clear();
    status_->setText(QString::fromStdString(error.what()));
    return;
  }
  cellsDone_ = 0;
  view_->setMap(heatMapOf(spec_->layout, blankResult(model, *spec_)));
  markState();
  progress_->setRange(0, static_cast<int>(cellCount(spec_->sweep)));
  progress_->setValue(0);
  status_->setText(tr("Computing %1 cells…").arg(cellCount(spec_->sweep)));
  computeButton_->setEnabled(false);
  cancelButton_->setEnabled(true);
  runner_->start(model, document_->parameters(), spec_->sweep);
}

void MapPanel::cancel() {
  if (!runner_->isRunning()) return;
  runner_->cancel();
  status_->setText(tr("Cancelled after %1 cells.").arg(cellsDone_));
  computeButton_->setEnabled(true);
  cancelButton_->setEnabled(false);
}

bool MapPanel::isComputing() const { return runner_->isRunning(); }

QString MapPanel::status() const { return status_->text(); }

void MapPanel::onBlock(const SweepResult& block) {
  HeatMap map = view_->map();
  for (long k = 0; k < block.count; ++k)
    map.values[static_cast<std::size_t>(block.first + k)] =
        block.tomMax[static_cast<std::size_t>(k)];
  cellsDone_ += block.count;
  view_->setMap(map);
}

void MapPanel::markState() {
  if (!spec_ || !view_->hasMap() || !document_->hasRobot()) return;
  HeatMap map = view_->map();
  const Model& model = document_->model();
  const State& state = document_->state();
  const auto inside = [](const std::vector<double>& values, double v) {
    return v >= values.front() && v <= values.back();
  };
  map.markX = mapAxisValue(model, *spec_, 0, state);
  map.markY = map.y.empty() ? document_->report().tomMax : mapAxisValue(model, *spec_, 1, state);
  map.marked = inside(map.x, map.markX) && (map.y.empty() || inside(map.y, map.markY));
  map.markLabel = "current state";
  view_->setMap(map);
}

void MapPanel::jumpTo(long cell) {
  if (!spec_ || !document_->hasRobot()) return;
  if (!std::isfinite(view_->map().values[static_cast<std::size_t>(cell)])) {
    status_->setText(tr("Cell %1 is out of the tool's reach, or not computed yet.").arg(cell));
    return;
  }
  const Model& model = document_->model();
  SweepWorkspace ws(model, spec_->sweep);
  State state = spec_->sweep.base;
  if (!cellState(model, spec_->sweep, cell, ws, state)) return;
  document_->setState(state);
}

}  // namespace tipover::studio
