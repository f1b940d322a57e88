// The editing panels: the arm's joints, and the platform's motion with the environment.
// Each writes into the StudioDocument through its setters and follows evaluated() back, so a
// value changed elsewhere (a reset, a session, the avoidance) shows here at once.
#pragma once

#include <QWidget>
#include <vector>

class QDoubleSpinBox;
class QSlider;
class QWidget;

namespace tipover::studio {

class StudioDocument;

class JointPanel : public QWidget {
  Q_OBJECT

 public:
  explicit JointPanel(StudioDocument* document, QWidget* parent = nullptr);

  // Joint i's slider and position box (degrees, or mm for a prismatic joint), for tests.
  [[nodiscard]] QSlider* slider(int joint) const { return rows_[joint].slider; }
  [[nodiscard]] QDoubleSpinBox* positionBox(int joint) const { return rows_[joint].position; }

 private:
  struct Row {
    QSlider* slider = nullptr;
    QDoubleSpinBox* position = nullptr;
    QDoubleSpinBox* rate = nullptr;
    QDoubleSpinBox* acceleration = nullptr;
    double displayPerSi = 1.0;  // degrees per radian or mm per metre
  };
  void rebuild();
  void showState();

  StudioDocument* document_;
  QWidget* rowsHolder_ = nullptr;
  std::vector<Row> rows_;
};

class MotionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MotionPanel(StudioDocument* document, QWidget* parent = nullptr);

 private:
  void showState();

  StudioDocument* document_;
  std::vector<QDoubleSpinBox*> velocity_, acceleration_, payloadCom_, toolForce_, toolMoment_;
  QDoubleSpinBox* slope_ = nullptr;
  QDoubleSpinBox* heading_ = nullptr;
  QDoubleSpinBox* payloadMass_ = nullptr;
  bool showing_ = false;
};

}  // namespace tipover::studio
