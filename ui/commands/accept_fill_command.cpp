#include "ui/commands/accept_fill_command.h"

#include <QCoreApplication>

#include "ui/document/document.h"

namespace chaoreo {

AcceptFillCommand::AcceptFillCommand(Document* document, int variation, ProjectFill fill,
                                     QUndoCommand* parent)
    : AcceptFillCommand(document, variation, std::vector<ProjectFill>{std::move(fill)}, parent) {}

AcceptFillCommand::AcceptFillCommand(Document* document, int variation,
                                     std::vector<ProjectFill> fills, QUndoCommand* parent)
    : QUndoCommand(parent), document_(document), variation_(variation), fills_(std::move(fills)) {
  if (fills_.size() == 1) {
    setText(QCoreApplication::translate("AcceptFillCommand", "Smooth transition at frame %1")
                .arg(fills_.front().transitionIndex));
  } else {
    setText(QCoreApplication::translate("AcceptFillCommand", "Smooth %n transition(s)", nullptr,
                                        static_cast<int>(fills_.size())));
  }
}

void AcceptFillCommand::redo() {
  positions_ = document_->insertFills(variation_, fills_);
}

void AcceptFillCommand::undo() {
  document_->removeFills(variation_, positions_);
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
