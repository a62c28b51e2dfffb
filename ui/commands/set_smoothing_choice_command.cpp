#include "ui/commands/set_smoothing_choice_command.h"

#include <QCoreApplication>

#include "ui/document/document.h"

namespace chaoreo {

SetSmoothingChoiceCommand::SetSmoothingChoiceCommand(Document* document, SmoothingChoice after)
    : document_(document), before_(document->smoothingChoice()), after_(after) {
  setText(QCoreApplication::translate("SetSmoothingChoiceCommand", "Smooth with %1, %2")
              .arg(QString::fromStdString(after_.describe()),
                   after_.mode == SmoothingMode::Insert
                       ? QCoreApplication::translate("SetSmoothingChoiceCommand", "inserted")
                       : QCoreApplication::translate("SetSmoothingChoiceCommand", "keep length")));
}

void SetSmoothingChoiceCommand::redo() {
  document_->setSmoothingChoice(after_);
}

void SetSmoothingChoiceCommand::undo() {
  document_->setSmoothingChoice(before_);
}

bool SetSmoothingChoiceCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const SetSmoothingChoiceCommand*>(other);
  // Only a value spun on in the same unit and mode as this step's merges into it.
  const bool sameKind = edit->document_ == document_ && edit->before_ == after_ &&
                        edit->after_.unit == after_.unit && edit->after_.mode == after_.mode &&
                        before_.unit == after_.unit && before_.mode == after_.mode;
  if (!sameKind) return false;
  after_ = edit->after_;
  setText(edit->text());
  setObsolete(after_ == before_);
  return true;
}

}  // namespace chaoreo
