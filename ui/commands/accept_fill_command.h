#pragma once
// Accepting a previewed smoothing: the fill (found once by the search, kept here) is spliced
// into its variation; undo takes it out again. RemoveFillCommand is the reverse edit.

#include <QUndoCommand>

#include "core/project/project.h"

namespace chaoreo {

class Document;

class AcceptFillCommand : public QUndoCommand {
 public:
  AcceptFillCommand(Document* document, int variation, ProjectFill fill,
                    QUndoCommand* parent = nullptr);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  int variation_;
  ProjectFill fill_;
  int position_ = 0;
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
