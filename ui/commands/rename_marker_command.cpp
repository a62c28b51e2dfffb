#include "ui/commands/rename_marker_command.h"

#include <QCoreApplication>

namespace chaoreo {

RenameMarkerCommand::RenameMarkerCommand(Document* document, int position, QString label)
    : document_(document),
      clipIndex_(document->activeClipIndex()),
      position_(position),
      before_(document->markers().at(static_cast<std::size_t>(position)).label),
      after_(std::move(label)) {
  setText(QCoreApplication::translate("Commands", "Rename Marker \"%1\" to \"%2\"")
              .arg(before_, after_));
  // Renaming to the same name is no edit.
  setObsolete(before_ == after_);
}

void RenameMarkerCommand::redo() {
  document_->setActiveClip(clipIndex_);
  document_->renameMarker(position_, after_);
}

void RenameMarkerCommand::undo() {
  document_->setActiveClip(clipIndex_);
  document_->renameMarker(position_, before_);
}

}  // namespace chaoreo
