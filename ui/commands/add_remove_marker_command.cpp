#include "ui/commands/add_remove_marker_command.h"

#include <QCoreApplication>

namespace chaoreo {

AddRemoveMarkerCommand::AddRemoveMarkerCommand(Document* document, TimelineMarker marker)
    : document_(document), marker_(std::move(marker)), adds_(true) {
  setText(QCoreApplication::translate("Commands", "Add Marker \"%1\"").arg(marker_.label));
}

AddRemoveMarkerCommand::AddRemoveMarkerCommand(Document* document, int position)
    : document_(document),
      marker_(document->markers().at(position)),
      position_(position),
      adds_(false) {
  setText(QCoreApplication::translate("Commands", "Remove Marker \"%1\"").arg(marker_.label));
}

void AddRemoveMarkerCommand::add() {
  position_ = document_->insertMarker(marker_);
}
void AddRemoveMarkerCommand::remove() {
  document_->removeMarker(position_);
}

void AddRemoveMarkerCommand::redo() {
  adds_ ? add() : remove();
}
void AddRemoveMarkerCommand::undo() {
  adds_ ? remove() : add();
}

}  // namespace chaoreo
