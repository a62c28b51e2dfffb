#include "ui/workflow/set_model_command.h"

#include "ui/workflow/workflow_session.h"

namespace chaoreo {

SetModelCommand::SetModelCommand(WorkflowSession* session,
                                 std::shared_ptr<const GrammarModel> model, const QString& text)
    : session_(session), model_(std::move(model)), previous_(session->sharedModel()) {
  setText(text);
}

void SetModelCommand::redo() {
  session_->setModel(model_);
}

void SetModelCommand::undo() {
  session_->setModel(previous_);
}

}  // namespace chaoreo
