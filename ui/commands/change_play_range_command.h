#pragma once
// Sets the active clip's in/out range. Consecutive changes while dragging a handle merge
// into one undo step until the drag ends (setOpen(false)).

#include <QUndoCommand>

#include "ui/document/editor_document.h"

namespace chaoreo {

class ChangePlayRangeCommand : public QUndoCommand {
 public:
  // `open`: part of a drag still in progress, so the next change merges into this one.
  ChangePlayRangeCommand(EditorDocument* document, FrameRange range, bool open = false);

  void redo() override;
  void undo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  static constexpr int kId = 0x5261;  // unique among Chaoreo's mergeable commands
  EditorDocument* document_;
  int clipIndex_;
  FrameRange before_;
  FrameRange after_;
  bool open_;
};

}  // namespace chaoreo
