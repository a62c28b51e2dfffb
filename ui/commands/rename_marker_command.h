#pragma once
// Gives a timeline marker a new name ("M3" becomes "turn"); undo gives the old one back. The
// marker belongs to one clip: undo and redo show that clip again if the user switched since.

#include <QUndoCommand>

#include "ui/document/document.h"

namespace chaoreo {

class RenameMarkerCommand : public QUndoCommand {
 public:
  // Renames the marker at `position` in document->markers(); requires a valid position.
  RenameMarkerCommand(Document* document, int position, QString label);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  int clipIndex_;
  int position_;
  QString before_;
  QString after_;
};

}  // namespace chaoreo
