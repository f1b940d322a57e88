// The teaching view's aids around the 3D view. ExplainCaption: the Explain overlay's sentence
// under the view. StatusBanner: one large word (SAFE, AVOIDING,
// STOP, TIPPING; app statusBanner) in its colour, at the top of the view. TipIllustration:
// during playback, once TOM_max passes 0, the robot turns about the critical axis (an
// animation, labelled as an illustration: the core's model ends at the tip), and comes back
// when TOM_max is negative again or the playback ends.
#pragma once

#include <QElapsedTimer>
#include <QLabel>
#include <QTimer>

#include "tipover/scene/scene.hpp"

namespace tipover::studio {

class StudioDocument;

class StatusBanner : public QLabel {
  Q_OBJECT

 public:
  // A child of `view`, kept at its top centre.
  StatusBanner(StudioDocument* document, QWidget* view);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void refresh();
  void place();

  StudioDocument* document_;
};

// The Explain overlay's sentence (app explainSentence, in the scene's overlay), under the 3D
// view; shown while the overlay is.
class ExplainCaption : public QLabel {
  Q_OBJECT

 public:
  explicit ExplainCaption(StudioDocument* document, QWidget* parent = nullptr);

 private:
  void refresh();

  StudioDocument* document_;
};

class TipIllustration : public QObject {
  Q_OBJECT

 public:
  explicit TipIllustration(StudioDocument* document, QObject* parent = nullptr);

  [[nodiscard]] bool active() const { return clock_.isValid(); }
  [[nodiscard]] double angle() const { return angle_; }  // rad, the turn shown
  [[nodiscard]] int axis() const { return axis_; }
  // The document's scene turned by angle() about axis(); the document's scene when inactive.
  [[nodiscard]] const Scene& scene() const;
  // "illustration: tipping about TOA12", or empty when inactive.
  [[nodiscard]] QString caption() const;

 signals:
  void changed();

 private:
  void onEvaluated();
  void advance();

  StudioDocument* document_;
  QTimer frames_;
  QElapsedTimer clock_;  // valid while tipping
  int axis_ = 0;
  double angle_ = 0.0;
  Scene tilted_;
};

}  // namespace tipover::studio
