// The undoable edits of Tipover Studio, on the StudioDocument's QUndoStack: a change of the
// state (a slider drag is one command: the edits of one gesture merge), a change of the
// parameters (margins, scheme, period), and a camera preset. An edit made while a scenario is
// shown forks a live state from the shown instant; its undo shows the run again at that
// instant, so no edit discards a run.
#pragma once

#include <QUndoCommand>
#include <memory>

#include "tipover/core/parameters.hpp"
#include "tipover/core/state.hpp"
#include "tipover/scene/camera.hpp"

namespace tipover::studio {

class RobotView;
class StudioDocument;
struct Playback;

// What a state edit was made over: the run shown (if any), its instant, and the state live
// editing held before the run.
struct ForkedRun {
  std::shared_ptr<Playback> run;
  int sample = 0;
  State editedBefore;
};

class StateCommand : public QUndoCommand {
 public:
  // `gesture` > 0: the number of the gesture (a slider drag) the edit belongs to; consecutive
  // edits of one gesture merge into one command.
  StateCommand(StudioDocument* document, State before, State after, const QString& text,
               int gesture, std::unique_ptr<ForkedRun> forked);
  ~StateCommand() override;
  void redo() override;
  void undo() override;
  [[nodiscard]] int id() const override { return gesture_ > 0 ? kId : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  static constexpr int kId = 1;
  StudioDocument* document_;
  State before_, after_;
  int gesture_;
  std::unique_ptr<ForkedRun> forked_;
};

class ParametersCommand : public QUndoCommand {
 public:
  ParametersCommand(StudioDocument* document, Parameters before, Parameters after,
                    const QString& text);
  void redo() override;
  void undo() override;

 private:
  StudioDocument* document_;
  Parameters before_, after_;
};

class CameraCommand : public QUndoCommand {
 public:
  CameraCommand(RobotView* view, const Camera& before, const Camera& after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  RobotView* view_;
  Camera before_, after_;
};

}  // namespace tipover::studio
