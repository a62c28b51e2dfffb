#pragma once
// Corrects the rate a clip was captured at when its file's header is wrong (the CMU salsa
// takes say 120 fps for a 60 fps capture): every clock, the ruler, playback and export follow.

#include <QUndoCommand>

#include "ui/document/document.h"

namespace chaoreo {

class SetCaptureRateCommand : public QUndoCommand {
 public:
  // `framesPerSecond` 0 goes back to the header's rate.
  SetCaptureRateCommand(Document* document, int clipIndex, double framesPerSecond);

  void redo() override { document_->setCaptureRate(clipIndex_, rate_); }
  void undo() override { document_->setCaptureRate(clipIndex_, previous_); }

 private:
  Document* document_;
  int clipIndex_;
  double rate_;
  double previous_;
};

// Pushes the edit of clip `clipIndex`'s capture rate to `framesPerSecond`, unless it changes
// nothing. The header's own rate (within the 2 decimals the fields show: a header frame time of
// 0.008333 s is 120.0048 fps) is stored as no correction, so the project follows the file.
// Shared by the Inspector's field and the Corpus table's fps column. Returns whether it pushed.
bool pushCaptureRateEdit(Document* document, int clipIndex, double framesPerSecond);

}  // namespace chaoreo
