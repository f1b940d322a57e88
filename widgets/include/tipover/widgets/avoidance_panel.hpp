// The avoidance panel: Algorithm 1's answer for the instant (state, action and reason, the
// suggested joint rates and platform velocity change, σ and TOM_max now and one period on);
// at "stop" the recovery (planRecovery, in the app layer's words); "apply one step", which
// applies exactly the state whose numbers it shows; and auto-avoid: the simulator from the
// edited state (run on the document's worker), until safe, stopped or the time set.
#pragma once

#include <QWidget>

#include "tipover/widgets/playback.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableView;
class QVBoxLayout;

namespace tipover::studio {

class StudioDocument;

class AvoidancePanel : public QWidget {
  Q_OBJECT

 public:
  explicit AvoidancePanel(StudioDocument* document, QWidget* parent = nullptr);
  [[nodiscard]] QTableView* table() const { return table_; }  // on a SuggestionModel
  [[nodiscard]] QLabel* actionLabel() const { return action_; }
  [[nodiscard]] QLabel* statusLabel() const { return status_; }
  [[nodiscard]] QComboBox* schemeBox() const { return scheme_; }
  // At stop: what the recovery does, how long it takes, the TOM_max it reaches.
  [[nodiscard]] QLabel* recoveryLabel() const { return recovery_; }
  // What "apply one step" gives: TOM_max and σ of the state it applies.
  [[nodiscard]] QLabel* stepLabel() const { return stepPrediction_; }
  [[nodiscard]] QPushButton* stepButton() const { return step_; }
  [[nodiscard]] QPushButton* autoAvoidButton() const { return autoAvoid_; }
  [[nodiscard]] QDoubleSpinBox* autoAvoidDuration() const { return duration_; }
  // While an auto-avoid run is simulated or played, the button stops it.
  void setAutoAvoidActive(bool active);

 signals:
  void runRequested(const tipover::studio::ScenarioSource& source);  // an auto-avoid run
  void stopRequested();                                              // stop the auto-avoid run

 private:
  // The recovery and step labels, "apply one step", auto-avoid and its duration.
  void addStepAndAutoAvoid(QVBoxLayout* layout);
  void refresh();
  void refreshStep();
  void writeOptions();

  StudioDocument* document_;
  QComboBox* scheme_;
  QDoubleSpinBox* period_;
  QLabel* status_;
  QLabel* action_;
  QLabel* reason_;
  QLabel* recovery_;
  QLabel* stepPrediction_;
  QTableView* table_;
  QPushButton* step_;
  QPushButton* autoAvoid_;
  QDoubleSpinBox* duration_;
  bool autoAvoidActive_ = false;
};

}  // namespace tipover::studio
