#include "ui/commands/set_model_command.h"

#include "ui/document/document.h"

namespace chaoreo {

SetModelCommand::SetModelCommand(Document* document, std::shared_ptr<const GrammarModel> model,
                                 const QString& path, const QString& text)
    : document_(document),
      model_(std::move(model)),
      path_(path),
      previous_(document->sharedModel()),
      previousPath_(document->modelPath()) {
  setText(text);
}

void SetModelCommand::redo() {
  document_->setModelPath(path_);
  document_->setModel(model_);
}

void SetModelCommand::undo() {
  document_->setModelPath(previousPath_);
  document_->setModel(previous_);
}

}  // namespace chaoreo
