#pragma once
// Names a take's dancer or gives her a colour (the Inspector's Dancer row): the viewer, its
// caption and a video of the clip follow. One undo step per edit.

#include <QUndoCommand>

#include "ui/document/document.h"

namespace chaoreo {

class SetDancerCommand : public QUndoCommand {
 public:
  SetDancerCommand(Document* document, int clipIndex, ProjectDancer dancer);

  void redo() override { document_->setDancer(clipIndex_, dancer_); }
  void undo() override { document_->setDancer(clipIndex_, previous_); }

 private:
  Document* document_;
  int clipIndex_;
  ProjectDancer dancer_;
  ProjectDancer previous_;
};

// Pushes the edit of clip `clipIndex`'s dancer, unless it changes nothing, the clip is derived
// (a variation is drawn in its place's colour) or the dancer cannot be saved (a colour that is
// not #rrggbb, a name past kMaxDancerNameLength). Returns whether it pushed.
bool pushDancerEdit(Document* document, int clipIndex, ProjectDancer dancer);

}  // namespace chaoreo
