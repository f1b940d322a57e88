// The scenario panel: choose one of the paper's cases (1–4, scheme 1–3 — the document's
// parameters' scheme, λ for case 1) or a
// scenario file, then play it on a timeline: play and pause (real time times a speed
// factor, driven by a QTimer), one sample back or forward, a scrub slider and the time in
// seconds; "Back to live" returns to live editing. It only moves the StudioDocument's
// playback; every other view follows the document.
#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "tipover/widgets/playback.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QToolButton;

namespace tipover::studio {

class StudioDocument;

class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TimelinePanel(StudioDocument* document, QWidget* parent = nullptr);

  // The paper case the controls select.
  [[nodiscard]] ScenarioSource selectedPaperCase() const;

  void play();
  void pause();
  void stepBy(int samples);      // ± samples from the one shown; pauses
  void setSpeed(double factor);  // simulated seconds per wall-clock second
  [[nodiscard]] double speed() const;
  [[nodiscard]] bool isPlaying() const { return clock_.isValid(); }

  // For tests and the window's menu.
  [[nodiscard]] QSlider* slider() const { return slider_; }
  [[nodiscard]] QLabel* timeLabel() const { return time_; }

 signals:
  void runRequested(const tipover::studio::ScenarioSource& source);
  void openFileRequested();
  void playingChanged(bool playing);

 private:
  void fillCaseChoices();  // the paper's cases and schemes, and case 1's λ
  void selectPaperCase(const ScenarioSource& source);
  void onScenarioChanged();
  void showInstant();
  void showScheme();  // the document's (one source with the avoidance panel's)
  void advance();
  void seek(int sample);

  StudioDocument* document_;
  QComboBox* case_;
  QComboBox* scheme_;
  QDoubleSpinBox* lambda_;
  QLabel* title_;
  QToolButton* back_;
  QToolButton* play_;
  QToolButton* forward_;
  QSlider* slider_;
  QLabel* time_;
  QComboBox* speed_;
  QPushButton* live_;
  QTimer frames_;
  QElapsedTimer clock_;      // valid while playing
  double playedFrom_ = 0.0;  // s, the simulated time when the clock started
};

// The run going on, for the status bar: its title, a progress bar and Cancel; hidden while
// nothing is simulated.
class SimulationProgress : public QWidget {
  Q_OBJECT

 public:
  explicit SimulationProgress(StudioDocument* document, QWidget* parent = nullptr);
  [[nodiscard]] QProgressBar* bar() const { return bar_; }
  [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }

 private:
  void onStarted(const QString& title);

  QLabel* title_;
  QProgressBar* bar_;
  QPushButton* cancel_;
};

}  // namespace tipover::studio
