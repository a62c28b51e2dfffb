#include "ui/commands/edit_variation_parameters_command.h"

#include <QCoreApplication>

#include "ui/document/document.h"

namespace chaoreo {

EditVariationParametersCommand::EditVariationParametersCommand(Document* document,
                                                               VariationParameters before,
                                                               VariationParameters after,
                                                               const QString& field, int gesture)
    : document_(document),
      before_(std::move(before)),
      after_(std::move(after)),
      field_(field),
      gesture_(gesture) {
  setText(QCoreApplication::translate("EditVariationParametersCommand", "Change %1").arg(field));
}

void EditVariationParametersCommand::redo() {
  document_->setVariationParameters(after_);
}

void EditVariationParametersCommand::undo() {
  document_->setVariationParameters(before_);
}

bool EditVariationParametersCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditVariationParametersCommand*>(other);
  if (edit->document_ != document_ || edit->field_ != field_ || edit->gesture_ != gesture_) {
    return false;
  }
  after_ = edit->after_;
  setObsolete(after_ == before_);  // spun back to where it started: no step at all
  return true;
}

}  // namespace chaoreo
