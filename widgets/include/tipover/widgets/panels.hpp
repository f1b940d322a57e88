// The editing panels: the arm's joints, and the platform's motion with the environment.
// Each writes into the StudioDocument through its setters and follows evaluated() back, so a
// value changed elsewhere (a reset, a session, the avoidance) shows here at once.
#pragma once

#include <QList>
#include <QString>
#include <QWidget>
#include <array>
#include <functional>
#include <vector>

class QDoubleSpinBox;
class QFormLayout;
class QGridLayout;
class QGroupBox;
class QLabel;
class QSlider;
class QToolButton;
class QVBoxLayout;
class QWidget;

namespace tipover {
struct State;
}

namespace tipover::studio {

class StudioDocument;

class JointPanel : public QWidget {
  Q_OBJECT

 public:
  explicit JointPanel(StudioDocument* document, QWidget* parent = nullptr);

  // Joint i's slider and position box (degrees, or mm for a prismatic joint), for tests.
  [[nodiscard]] QSlider* slider(int joint) const { return rows_[joint].slider; }
  [[nodiscard]] QDoubleSpinBox* positionBox(int joint) const { return rows_[joint].position; }
  // The joints' groups, one per chain (jointChains), for tests: the header naming the chain and
  // the widget holding its rows.
  [[nodiscard]] int groupCount() const { return groupCount_; }
  [[nodiscard]] QToolButton* groupHeader(int group) const { return sections_[group].toggle; }
  [[nodiscard]] QWidget* groupBody(int group) const { return sections_[group].body; }
  // Marks the position boxes of `joints` (the ones a 3D drag moves); an empty list clears.
  void highlightJoints(const QList<int>& joints);

 private:
  struct Row {
    QSlider* slider = nullptr;
    QDoubleSpinBox* position = nullptr;
    QDoubleSpinBox* rate = nullptr;
    QDoubleSpinBox* acceleration = nullptr;
    double displayPerSi = 1.0;  // degrees per radian or mm per metre
  };
  struct Section {
    QToolButton* toggle = nullptr;
    QWidget* body = nullptr;
  };
  void rebuild();
  // A collapsible section under a header `title` in `layout`: the widget to fill.
  QWidget* addSection(QVBoxLayout* layout, const QString& title, const QString& tip, bool open);
  // Joint i's name, slider and position box on line `line` of its chain's grid.
  void addPositionRow(int joint, int line, QGridLayout* positions);
  // Joint i's rate and acceleration boxes in `rates`.
  void addRateRow(int joint, QGridLayout* rates);
  void showState();

  StudioDocument* document_;
  QWidget* rowsHolder_ = nullptr;
  std::vector<Row> rows_;          // by state joint
  std::vector<Section> sections_;  // the chains' groups, then the rates
  int groupCount_ = 0;
};

// What TOM_1 and TOM_2 mean in Algorithm 1, for tooltips.
[[nodiscard]] QString marginsExplanation();

class MotionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MotionPanel(StudioDocument* document, QWidget* parent = nullptr);
  // TOM_1 and TOM_2 (N·m), for tests.
  [[nodiscard]] QDoubleSpinBox* tom1Box() const { return tom1_; }
  [[nodiscard]] QDoubleSpinBox* tom2Box() const { return tom2_; }
  [[nodiscard]] QDoubleSpinBox* payloadMassBox() const { return payloadMass_; }
  [[nodiscard]] QDoubleSpinBox* slopeBox() const { return slope_; }

 private:
  // Three boxes, one per component, under `title`; `write` sets component k of the state.
  struct Triple {
    QString title;
    std::array<QString, 3> names, units, tips;
    double range = 1.0;
    double step = 1.0;
    std::function<void(State&, int, double)> write;
  };
  // A box writes only its own component, so values the others show rounded are never
  // written back.
  void bind(QDoubleSpinBox* box, const QString& what, std::function<void(State&, double)> write);
  void addTriple(QFormLayout* form, std::vector<QDoubleSpinBox*>& boxes, const Triple& triple);
  QGroupBox* buildMotion();
  QGroupBox* buildGround();
  QGroupBox* buildPayload();
  QGroupBox* buildMargins();  // TOM_1 and TOM_2, the edited parameters'
  void writeMargins();
  void showState();

  StudioDocument* document_;
  std::vector<QDoubleSpinBox*> velocity_, acceleration_, payloadCom_, toolForce_, toolMoment_;
  QDoubleSpinBox* slope_ = nullptr;
  QDoubleSpinBox* heading_ = nullptr;
  QDoubleSpinBox* payloadMass_ = nullptr;
  QDoubleSpinBox* tom1_ = nullptr;
  QDoubleSpinBox* tom2_ = nullptr;
  QLabel* marginsProblem_ = nullptr;
  bool showing_ = false;
};

}  // namespace tipover::studio
