#pragma once
// Sets the active clip's in/out range. Consecutive changes while dragging a handle merge
// into one undo step until the drag ends (setOpen(false)).

#include <QUndoCommand>

#include "ui/commands/command_id.h"
#include "ui/document/document.h"

namespace chaoreo {

class ChangePlayRangeCommand : public QUndoCommand {
 public:
  // `open`: part of a drag still in progress, so the next change merges into this one.
  ChangePlayRangeCommand(Document* document, PlayRange range, bool open = false);

  void redo() override;
  void undo() override;
  int id() const override { return static_cast<int>(CommandId::ChangePlayRange); }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  int clipIndex_;
  PlayRange before_;
  PlayRange after_;
  bool open_;
};

}  // namespace chaoreo
