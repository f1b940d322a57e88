#include "tipover/widgets/panels.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>
#include <array>
#include <cmath>
#include <functional>

#include "tipover/app/robot.hpp"
#include "tipover/core/errors.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

namespace {

constexpr int kSliderStepsPerUnit = 10;        // slider resolution: 0.1° or 0.1 mm
constexpr double kSliderStepTolerance = 1e-6;  // in slider steps
constexpr int kNameWidth = 110;                // pixels a joint's name may take
constexpr double kBrakingDeceleration = 3.0;   // m/s², the motion panel's braking preset

QDoubleSpinBox* makeBox(double minimum, double maximum, double step, int decimals,
                        const QString& suffix, const QString& tip) {
  auto* box = new QDoubleSpinBox;
  box->setRange(minimum, maximum);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  box->setToolTip(tip);
  box->setKeyboardTracking(false);
  box->setMinimumWidth(92);
  return box;
}

// A joint's name within kNameWidth pixels, elided in the middle; the whole name in its tip.
QLabel* nameLabel(const QString& name, const QString& tip) {
  auto* label = new QLabel;
  label->setText(label->fontMetrics().elidedText(name, Qt::ElideMiddle, kNameWidth - 6));
  label->setToolTip(tip);
  label->setMaximumWidth(kNameWidth);
  return label;
}

// A finite limit for a widget range: the joint's own, or ±360° / ±2 m when unbounded.
double displayLimit(double limit, double fallback) {
  return std::isfinite(limit) ? limit : fallback;
}

}  // namespace

JointPanel::JointPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  rowsHolder_ = new QWidget;
  layout->addWidget(rowsHolder_);
  auto* reset = new QPushButton(tr("Reset arm"));
  reset->setToolTip(
      tr("Return the arm's joints, rates and accelerations to the model's initial state (the "
         "paper's q0 for paper-wmm); the platform's motion, the ground and the payload stay. "
         "Undo with Ctrl+Z."));
  connect(reset, &QPushButton::clicked, document_, &StudioDocument::resetArm);
  layout->addWidget(reset);
  layout->addStretch(1);
  connect(document_, &StudioDocument::robotChanged, this, &JointPanel::rebuild);
  connect(document_, &StudioDocument::evaluated, this, &JointPanel::showState);
  rebuild();
}

QWidget* JointPanel::addSection(QVBoxLayout* layout, const QString& title, const QString& tip,
                                bool open) {
  auto* toggle = new QToolButton;
  toggle->setText(title);
  toggle->setCheckable(true);
  toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toggle->setToolTip(tip);
  toggle->setStyleSheet(QStringLiteral("QToolButton { border: none; font-weight: bold; }"));
  layout->addWidget(toggle);
  auto* body = new QWidget;
  layout->addWidget(body);
  const auto show = [toggle, body](bool shown) {
    body->setVisible(shown);
    toggle->setArrowType(shown ? Qt::DownArrow : Qt::RightArrow);
  };
  connect(toggle, &QToolButton::toggled, body, show);
  toggle->setChecked(open);
  show(open);
  sections_.push_back({toggle, body});
  return body;
}

void JointPanel::rebuild() {
  delete rowsHolder_->layout();
  qDeleteAll(rowsHolder_->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
  rows_.clear();
  sections_.clear();
  if (!document_->hasRobot()) return;

  auto* layout = new QVBoxLayout(rowsHolder_);
  layout->setContentsMargins(0, 0, 0, 0);
  const Model& model = document_->model();
  rows_.resize(static_cast<std::size_t>(model.jointCount()));
  for (const JointChain& chain : jointChains(model)) {
    QWidget* body =
        addSection(layout, QString::fromStdString(chain.name),
                   tr("The chain of %n joint(s) starting at this joint: click to show or hide it.",
                      "", static_cast<int>(chain.joints.size())),
                   true);
    auto* grid = new QGridLayout(body);
    grid->setContentsMargins(12, 0, 0, 0);
    for (std::size_t k = 0; k < chain.joints.size(); ++k)
      addPositionRow(chain.joints[k], static_cast<int>(k), grid);
  }
  groupCount_ = static_cast<int>(sections_.size());
  QWidget* ratesBox = addSection(
      layout, tr("Rates and accelerations"),
      tr("Each joint's velocity dq/dt and acceleration d²q/dt²: they add the arm's inertial loads "
         "to the tip-over moments."),
      false);
  auto* rates = new QGridLayout(ratesBox);
  rates->setContentsMargins(0, 0, 0, 0);
  rates->addWidget(new QLabel(tr("joint")), 0, 0);
  rates->addWidget(new QLabel(tr("dq/dt")), 0, 1);
  rates->addWidget(new QLabel(tr("d²q/dt²")), 0, 2);
  for (int i = 0; i < model.jointCount(); ++i) addRateRow(i, rates);
  showState();
}

void JointPanel::addPositionRow(int i, int line, QGridLayout* positions) {
  const ArmJoint& joint = document_->model().joints()[i];
  const bool revolute = joint.type == JointType::Revolute;
  Row& row = rows_[static_cast<std::size_t>(i)];
  row.displayPerSi = revolute ? degrees(1.0) : 1000.0;
  const QString unit = revolute ? QStringLiteral(" °") : QStringLiteral(" mm");
  const double lower =
      displayLimit(joint.lowerLimit, revolute ? -2 * 3.14159265358979 : -2.0) * row.displayPerSi;
  const double upper =
      displayLimit(joint.upperLimit, revolute ? 2 * 3.14159265358979 : 2.0) * row.displayPerSi;
  const QString name = QString::fromStdString(joint.name);
  const QString tip = tr("%1: position of this arm joint, %2 to %3%4 (its limits).")
                          .arg(name)
                          .arg(lower, 0, 'f', 1)
                          .arg(upper, 0, 'f', 1)
                          .arg(unit);

  row.slider = new QSlider(Qt::Horizontal);
  // A limit a rounding error short of a slider step (−2π/3 rad is −119.99…°) still reaches it.
  row.slider->setRange(
      static_cast<int>(std::ceil(lower * kSliderStepsPerUnit - kSliderStepTolerance)),
      static_cast<int>(std::floor(upper * kSliderStepsPerUnit + kSliderStepTolerance)));
  row.slider->setToolTip(tip);
  row.slider->setMinimumWidth(100);
  row.position = makeBox(lower, upper, 1.0, 2, unit, tip);
  positions->addWidget(nameLabel(name, tip), line, 0);
  positions->addWidget(row.slider, line, 1);
  positions->addWidget(row.position, line, 2);

  const double scale = row.displayPerSi;
  // One drag, one undo command.
  connect(row.slider, &QSlider::sliderPressed, document_, &StudioDocument::beginGesture);
  connect(row.slider, &QSlider::sliderReleased, document_, &StudioDocument::endGesture);
  connect(row.slider, &QSlider::valueChanged, this, [this, i, scale](int value) {
    document_->setJointPosition(i, value / static_cast<double>(kSliderStepsPerUnit) / scale);
  });
  connect(row.position, &QDoubleSpinBox::valueChanged, this,
          [this, i, scale](double value) { document_->setJointPosition(i, value / scale); });
}

void JointPanel::addRateRow(int i, QGridLayout* rates) {
  const bool revolute = document_->model().joints()[i].type == JointType::Revolute;
  Row& row = rows_[static_cast<std::size_t>(i)];
  const QString name = QString::fromStdString(document_->model().joints()[i].name);
  const QString rateUnit = revolute ? QStringLiteral(" °/s") : QStringLiteral(" mm/s");
  const QString accelerationUnit = revolute ? QStringLiteral(" °/s²") : QStringLiteral(" mm/s²");
  row.rate = makeBox(-1e5, 1e5, 5.0, 1, rateUnit, tr("%1: joint velocity dq/dt.").arg(name));
  row.acceleration = makeBox(-1e6, 1e6, 10.0, 1, accelerationUnit,
                             tr("%1: joint acceleration d²q/dt².").arg(name));
  rates->addWidget(nameLabel(name, name), i + 1, 0);
  rates->addWidget(row.rate, i + 1, 1);
  rates->addWidget(row.acceleration, i + 1, 2);

  const double scale = row.displayPerSi;
  connect(row.rate, &QDoubleSpinBox::valueChanged, this,
          [this, i, scale](double value) { document_->setJointRate(i, value / scale); });
  connect(row.acceleration, &QDoubleSpinBox::valueChanged, this,
          [this, i, scale](double value) { document_->setJointAcceleration(i, value / scale); });
}

void JointPanel::highlightJoints(const QList<int>& joints) {
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i)
    rows_[i].position->setStyleSheet(joints.contains(i) ? "background: #ffd27f;" : "");
}

void JointPanel::showState() {
  if (!document_->hasRobot()) return;
  const State& state = document_->state();
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const Row& row = rows_[i];
    const QSignalBlocker a(row.slider), b(row.position), c(row.rate), d(row.acceleration);
    row.slider->setValue(
        static_cast<int>(std::lround(state.q[i] * row.displayPerSi * kSliderStepsPerUnit)));
    row.position->setValue(state.q[i] * row.displayPerSi);
    row.rate->setValue(state.qd[i] * row.displayPerSi);
    row.acceleration->setValue(state.qdd[i] * row.displayPerSi);
  }
}

MotionPanel::MotionPanel(StudioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildMotion());
  layout->addWidget(buildGround());
  layout->addWidget(buildPayload());
  layout->addWidget(buildMargins());
  auto* reset = new QPushButton(tr("Reset environment"));
  reset->setToolTip(
      tr("Return the platform's motion, the ground, the payload and the tool wrench to the "
         "model's initial state; the arm stays. Undo with Ctrl+Z."));
  connect(reset, &QPushButton::clicked, document_, &StudioDocument::resetEnvironment);
  layout->addWidget(reset);
  layout->addStretch(1);
  connect(document_, &StudioDocument::evaluated, this, &MotionPanel::showState);
  showState();
}

void MotionPanel::bind(QDoubleSpinBox* box, const QString& what,
                       std::function<void(State&, double)> write) {
  connect(box, &QDoubleSpinBox::valueChanged, this, [this, what, write](double value) {
    if (showing_ || !document_->hasRobot()) return;
    State s = document_->state();
    write(s, value);
    document_->setState(s, what);
  });
}

void MotionPanel::addTriple(QFormLayout* form, std::vector<QDoubleSpinBox*>& boxes,
                            const Triple& triple) {
  for (int k = 0; k < 3; ++k) {
    QDoubleSpinBox* box =
        makeBox(-triple.range, triple.range, triple.step, 3, triple.units[k], triple.tips[k]);
    boxes.push_back(box);
    auto* label = new QLabel(k == 0 ? triple.title + "  " + triple.names[k] : triple.names[k]);
    label->setToolTip(triple.tips[k]);
    form->addRow(label, box);
    bind(box, triple.title + " " + triple.names[k],
         [write = triple.write, k](State& s, double value) { write(s, k, value); });
  }
}

QGroupBox* MotionPanel::buildMotion() {
  auto* motion = new QGroupBox(tr("Platform motion (frame M)"));
  auto* form = new QFormLayout(motion);
  addTriple(form, velocity_,
            {tr("velocity"),
             {tr("v_x"), tr("v_y"), tr("ω_z")},
             {" m/s", " m/s", " rad/s"},
             {tr("Forward velocity of O_M, the vehicle centre on the ground."),
              tr("Sideways velocity of O_M (to the left)."),
              tr("Yaw rate of the vehicle: with v_x it makes centrifugal loads.")},
             5.0,
             0.05,
             [](State& s, int k, double v) { s.platform.velocity[k] = v; }});
  addTriple(
      form, acceleration_,
      {tr("acceleration"),
       {tr("a_x"), tr("a_y"), tr("α_z")},
       {" m/s²", " m/s²", " rad/s²"},
       {tr("Forward acceleration a_x = dv_x/dt: braking (negative) pitches the robot forward."),
        tr("Sideways acceleration a_y = dv_y/dt."), tr("Yaw acceleration α_z = dω_z/dt.")},
       20.0,
       0.1,
       [](State& s, int k, double v) { s.platform.acceleration[k] = v; }});
  auto* brake = new QPushButton(tr("Brake at %1 m/s²").arg(kBrakingDeceleration));
  brake->setToolTip(
      tr("A braking preset: a_x = −%1 m/s² against v_x (from 1 m/s forward when standing); the "
         "deceleration loads the front axis.")
          .arg(kBrakingDeceleration));
  connect(brake, &QPushButton::clicked, this, [this] {
    if (!document_->hasRobot()) return;
    State s = document_->state();
    if (s.platform.velocity.x() == 0.0) s.platform.velocity.x() = 1.0;
    s.platform.acceleration.x() = std::copysign(kBrakingDeceleration, -s.platform.velocity.x());
    document_->setState(s, tr("brake"));
  });
  form->addRow(brake);
  return motion;
}

QGroupBox* MotionPanel::buildGround() {
  auto* ground = new QGroupBox(tr("Ground"));
  auto* form = new QFormLayout(ground);
  slope_ = makeBox(-45, 45, 1, 2, " °",
                   tr("θ_m: pitch of the ground plane; positive raises +x of the ground."));
  heading_ =
      makeBox(-360, 360, 5, 2, " °",
              tr("φ_m: the vehicle's yaw on the slope; 0 with a positive slope faces uphill."));
  form->addRow(tr("slope θ_m"), slope_);
  form->addRow(tr("heading φ_m"), heading_);
  bind(slope_, tr("slope"), [](State& s, double v) { s.slope = radians(v); });
  bind(heading_, tr("heading"), [](State& s, double v) { s.heading = radians(v); });
  return ground;
}

QGroupBox* MotionPanel::buildPayload() {
  auto* payload = new QGroupBox(tr("Payload and tool"));
  auto* form = new QFormLayout(payload);
  payloadForm_ = form;
  payloadMass_ = makeBox(0, 1000, 0.5, 2, " kg",
                         tr("Mass of the payload, a point mass carried by the tool link."));
  form->addRow(tr("payload mass"), payloadMass_);
  bind(payloadMass_, tr("payload mass"), [](State& s, double v) { s.payload.mass = v; });
  addTriple(form, payloadCom_,
            {tr("COM"),
             {"x", "y", "z"},
             {" m", " m", " m"},
             {tr("Payload centre of mass, x in the tool link's frame."),
              tr("Payload centre of mass, y in the tool link's frame."),
              tr("Payload centre of mass, z in the tool link's frame.")},
             5.0,
             0.01,
             [](State& s, int k, double v) { s.payload.com[k] = v; }});
  addTriple(form, toolForce_,
            {tr("tool force"),
             {"f_x", "f_y", "f_z"},
             {" N", " N", " N"},
             {tr("Force the environment applies to the tool, x of the tool link's frame."),
              tr("Force on the tool, y of the tool link's frame."),
              tr("Force on the tool, z of the tool link's frame.")},
             1e4,
             5.0,
             [](State& s, int k, double v) { s.toolWrench[k] = v; }});
  addTriple(form, toolMoment_,
            {tr("tool moment"),
             {"n_x", "n_y", "n_z"},
             {" N·m", " N·m", " N·m"},
             {tr("Moment the environment applies to the tool about its origin, x of the tool "
                 "link's frame."),
              tr("Moment on the tool, y of the tool link's frame."),
              tr("Moment on the tool, z of the tool link's frame.")},
             1e4,
             1.0,
             [](State& s, int k, double v) { s.toolWrench[3 + k] = v; }});
  return payload;
}

QGroupBox* MotionPanel::buildMargins() {
  auto* margins = new QGroupBox(tr("Algorithm 1's margins"));
  margins->setToolTip(marginsExplanation());
  auto* form = new QFormLayout(margins);
  tom1_ = makeBox(-1e5, 1e5, 10, 1, " N·m",
                  tr("TOM_1: past it (TOM_max > TOM_1) Algorithm 1 stops the robot: red."));
  tom2_ = makeBox(-1e5, 1e5, 50, 1, " N·m",
                  tr("TOM_2: from it (TOM_max ≥ TOM_2) up to TOM_1 the avoidance acts: amber. "
                     "Below it the task goes on untouched: green."));
  marginsProblem_ = new QLabel;
  marginsProblem_->setWordWrap(true);
  marginsProblem_->setStyleSheet(QStringLiteral("color: #b01010"));
  marginsProblem_->hide();
  form->addRow(tr("stop TOM_1"), tom1_);
  form->addRow(tr("avoid TOM_2"), tom2_);
  form->addRow(marginsProblem_);
  for (QDoubleSpinBox* box : {tom1_, tom2_})
    connect(box, &QDoubleSpinBox::valueChanged, this, &MotionPanel::writeMargins);
  return margins;
}

void MotionPanel::writeMargins() {
  if (showing_ || !document_->hasRobot()) return;
  Parameters parameters = document_->editedParameters();
  parameters.margins = {tom1_->value(), tom2_->value()};
  try {
    document_->setParameters(parameters, tr("margins"));
    marginsProblem_->hide();
  } catch (const DescriptionError&) {
    marginsProblem_->setText(tr("TOM_2 must be below TOM_1: not applied."));
    marginsProblem_->show();
  }
}

QString marginsExplanation() {
  return QObject::tr(
      "Algorithm 1 (Ding et al. 2019) reads the largest tip-over moment TOM_max against two "
      "margins: below TOM_2 the robot is safe and the task goes on (green); from TOM_2 to TOM_1 "
      "the avoidance adjusts the arm and the platform (amber); past TOM_1 it stops the robot "
      "(red); past 0 a wheel lifts. The paper robot's margins are Table 1's: TOM_1 = −10 N·m, "
      "TOM_2 = −600 N·m.");
}

void MotionPanel::syncToolPayloadRows() {
  const Model& model = document_->model();
  std::vector<std::string> tools;
  for (const Model::Tool& tool : model.tools()) tools.push_back(tool.link);
  if (tools == payloadRowTools_) return;
  payloadRowTools_ = tools;
  for (QDoubleSpinBox* box : otherPayloadMass_) payloadForm_->removeRow(box);
  otherPayloadMass_.clear();
  for (int t = 1; t < model.toolCount(); ++t) {
    const QString link = QString::fromStdString(model.tools()[static_cast<std::size_t>(t)].link);
    QDoubleSpinBox* box = makeBox(0, 1000, 0.5, 2, " kg",
                                  tr("Mass of the payload carried by tool link %1.").arg(link));
    payloadForm_->insertRow(t, tr("payload at %1").arg(link), box);
    bind(box, tr("payload mass at %1").arg(link),
         [t](State& s, double v) { payloadAt(s, t).mass = v; });
    otherPayloadMass_.push_back(box);
  }
}

void MotionPanel::showState() {
  if (!document_->hasRobot()) return;
  syncToolPayloadRows();
  const State& s = document_->state();
  showing_ = true;
  const TipOverMargins& margins = document_->editedParameters().margins;
  tom1_->setValue(margins.tom1);
  tom2_->setValue(margins.tom2);
  for (int k = 0; k < 3; ++k) {
    velocity_[k]->setValue(s.platform.velocity[k]);
    acceleration_[k]->setValue(s.platform.acceleration[k]);
    payloadCom_[k]->setValue(s.payload.com[k]);
    toolForce_[k]->setValue(s.toolWrench[k]);
    toolMoment_[k]->setValue(s.toolWrench[3 + k]);
  }
  slope_->setValue(degrees(s.slope));
  heading_->setValue(degrees(s.heading));
  payloadMass_->setValue(s.payload.mass);
  for (std::size_t t = 0; t < otherPayloadMass_.size(); ++t)
    otherPayloadMass_[t]->setValue(s.otherPayloads[t].mass);
  showing_ = false;
}

}  // namespace tipover::studio
