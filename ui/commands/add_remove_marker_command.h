#pragma once
// Adds a timeline marker to the active clip, or removes one; undo does the opposite.

#include <QUndoCommand>

#include "ui/document/document.h"

namespace chaoreo {

class AddRemoveMarkerCommand : public QUndoCommand {
 public:
  // Adds `marker`.
  AddRemoveMarkerCommand(Document* document, TimelineMarker marker);
  // Removes the marker at `position` in document->markers(); requires a valid position.
  AddRemoveMarkerCommand(Document* document, int position);

  void redo() override;
  void undo() override;

 private:
  void add();
  void remove();

  Document* document_;
  TimelineMarker marker_;
  int position_ = -1;
  bool adds_;
};

}  // namespace chaoreo
