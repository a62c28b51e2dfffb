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

}  // namespace chaoreo
