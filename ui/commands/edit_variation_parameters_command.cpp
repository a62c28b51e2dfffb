#include "ui/workflow/edit_variation_parameters_command.h"

#include <QCoreApplication>

#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

EditVariationParametersCommand::EditVariationParametersCommand(WorkflowController* controller,
                                                               VariationParameters before,
                                                               VariationParameters after,
                                                               const QString& field)
    : controller_(controller),
      before_(std::move(before)),
      after_(std::move(after)),
      field_(field) {
  setText(QCoreApplication::translate("EditVariationParametersCommand", "Change %1").arg(field));
}

void EditVariationParametersCommand::redo() {
  controller_->setParameters(after_);
}

void EditVariationParametersCommand::undo() {
  controller_->setParameters(before_);
}

bool EditVariationParametersCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditVariationParametersCommand*>(other);
  if (edit->controller_ != controller_ || edit->field_ != field_) return false;
  after_ = edit->after_;
  setObsolete(after_ == before_);  // spun back to where it started: no step at all
  return true;
}

}  // namespace chaoreo
