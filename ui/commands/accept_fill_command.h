#pragma once
// Accepting previewed smoothings: the fills (found once by the search, kept here) are spliced
// into their variation; undo takes them out again. Accept of every preview is one edit, so one
// command holds all its fills and the variation is replayed once (it used to be one command
// and one whole replay per fill: 16 fills froze the window for half a second).
// RemoveFillCommand is the reverse edit.

#include <QUndoCommand>
#include <vector>

#include "core/project/project.h"

namespace chaoreo {

class Document;

class AcceptFillCommand : public QUndoCommand {
 public:
  AcceptFillCommand(Document* document, int variation, ProjectFill fill,
                    QUndoCommand* parent = nullptr);
  // Requires fills that overlap neither each other nor the variation's accepted fills.
  AcceptFillCommand(Document* document, int variation, std::vector<ProjectFill> fills,
                    QUndoCommand* parent = nullptr);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  int variation_;
  std::vector<ProjectFill> fills_;
  std::vector<int> positions_;  // where redo put them
};

class RemoveFillCommand : public QUndoCommand {
 public:
  RemoveFillCommand(Document* document, int variation, int position);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  int variation_;
  int position_;
  ProjectFill fill_;
};

}  // namespace chaoreo
