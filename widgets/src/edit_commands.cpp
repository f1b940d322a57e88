#include "tipover/widgets/edit_commands.hpp"

#include "tipover/widgets/robot_view.hpp"
#include "tipover/widgets/studio_document.hpp"

namespace tipover::studio {

StateCommand::StateCommand(StudioDocument* document, State before, State after, const QString& text,
                           int gesture, std::unique_ptr<ForkedRun> forked)
    : QUndoCommand(text),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)),
      gesture_(gesture),
      forked_(std::move(forked)) {}

StateCommand::~StateCommand() = default;

void StateCommand::redo() { document_->applyState(after_); }

void StateCommand::undo() {
  if (forked_)
    document_->restoreRun(forked_->run, forked_->sample, forked_->editedBefore);
  else
    document_->applyState(before_);
}

bool StateCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const StateCommand*>(other);
  if (next->gesture_ != gesture_ || next->forked_) return false;
  after_ = next->after_;
  // A drag that ends where it started leaves nothing to undo.
  setObsolete(!forked_ && sameState(before_, after_));
  return true;
}

ParametersCommand::ParametersCommand(StudioDocument* document, Parameters before, Parameters after,
                                     const QString& text)
    : QUndoCommand(text),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)) {}

void ParametersCommand::redo() { document_->applyParameters(after_); }
void ParametersCommand::undo() { document_->applyParameters(before_); }

CameraCommand::CameraCommand(RobotView* view, const Camera& before, const Camera& after,
                             const QString& text)
    : QUndoCommand(text), view_(view), before_(before), after_(after) {}

void CameraCommand::redo() { view_->setCamera(after_); }
void CameraCommand::undo() { view_->setCamera(before_); }

}  // namespace tipover::studio
