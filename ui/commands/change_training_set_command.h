#pragma once
// Marks a clip as part of the training corpus, or takes it out.

#include <QUndoCommand>

#include "ui/document/document.h"

namespace chaoreo {

class ChangeTrainingSetCommand : public QUndoCommand {
 public:
  ChangeTrainingSetCommand(Document* document, int clipIndex, bool training);

  void redo() override { document_->setTraining(clipIndex_, training_); }
  void undo() override { document_->setTraining(clipIndex_, !training_); }

 private:
  Document* document_;
  int clipIndex_;
  bool training_;
};

}  // namespace chaoreo
