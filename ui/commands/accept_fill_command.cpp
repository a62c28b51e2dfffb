#include "ui/workflow/accept_fill_command.h"

#include <QCoreApplication>

#include "ui/workflow/workflow_session.h"

namespace chaoreo {

AcceptFillCommand::AcceptFillCommand(WorkflowSession* session, int variation, ProjectFill fill,
                                     QUndoCommand* parent)
    : QUndoCommand(parent), session_(session), variation_(variation), fill_(std::move(fill)) {
  setText(QCoreApplication::translate("AcceptFillCommand", "Smooth transition at frame %1")
              .arg(fill_.transitionIndex));
}

void AcceptFillCommand::redo() {
  position_ = session_->insertFill(variation_, fill_);
}

void AcceptFillCommand::undo() {
  session_->removeFill(variation_, position_);
}

RemoveFillCommand::RemoveFillCommand(WorkflowSession* session, int variation, int position)
    : session_(session), variation_(variation), position_(position) {
  setText(QCoreApplication::translate("RemoveFillCommand", "Remove smoothing"));
}

void RemoveFillCommand::redo() {
  fill_ = session_->removeFill(variation_, position_);
}

void RemoveFillCommand::undo() {
  session_->insertFill(variation_, fill_);
}

}  // namespace chaoreo
