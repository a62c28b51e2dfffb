#include "ui/commands/change_play_range_command.h"

#include <QCoreApplication>

namespace chaoreo {

ChangePlayRangeCommand::ChangePlayRangeCommand(Document* document, PlayRange range, bool open)
    : document_(document),
      clipIndex_(document->activeClipIndex()),
      before_(document->playRange()),
      after_(range),
      open_(open) {
  setText(QCoreApplication::translate("Commands", "Change Play Range"));
  // A drag that ends where it began leaves no undo step.
  setObsolete(before_ == after_ && !open_);
}

void ChangePlayRangeCommand::redo() {
  // The range belongs to one clip: show that clip again if the user switched since.
  document_->setActiveClip(clipIndex_);
  document_->setPlayRange(after_);
}

void ChangePlayRangeCommand::undo() {
  document_->setActiveClip(clipIndex_);
  document_->setPlayRange(before_);
}

bool ChangePlayRangeCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const ChangePlayRangeCommand*>(other);
  if (!open_ || next->clipIndex_ != clipIndex_) return false;
  after_ = next->after_;
  open_ = next->open_;
  setObsolete(before_ == after_ && !open_);
  return true;
}

}  // namespace chaoreo
