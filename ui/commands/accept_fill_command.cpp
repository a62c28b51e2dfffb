#include "ui/commands/accept_fill_command.h"

#include <QCoreApplication>

#include "ui/document/document.h"

namespace chaoreo {

AcceptFillCommand::AcceptFillCommand(Document* document, int variation, ProjectFill fill,
                                     QUndoCommand* parent)
    : QUndoCommand(parent), document_(document), variation_(variation), fill_(std::move(fill)) {
  setText(QCoreApplication::translate("AcceptFillCommand", "Smooth transition at frame %1")
              .arg(fill_.transitionIndex));
}

void AcceptFillCommand::redo() {
  position_ = document_->insertFill(variation_, fill_);
}

void AcceptFillCommand::undo() {
  document_->removeFill(variation_, position_);
}

RemoveFillCommand::RemoveFillCommand(Document* document, int variation, int position)
    : document_(document), variation_(variation), position_(position) {
  setText(QCoreApplication::translate("RemoveFillCommand", "Remove smoothing"));
}

void RemoveFillCommand::redo() {
  fill_ = document_->removeFill(variation_, position_);
}

void RemoveFillCommand::undo() {
  document_->insertFill(variation_, fill_);
}

}  // namespace chaoreo
