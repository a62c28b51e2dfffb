#pragma once
// "Generate variation": adds a variation computed once, before the command is pushed, and
// kept in the command, so redo does not recompute it.

#include <QUndoCommand>

#include "core/project/variation_generation.h"

namespace chaoreo {

class Document;

class GenerateVariationCommand : public QUndoCommand {
 public:
  GenerateVariationCommand(Document* document, GeneratedVariation result);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  GeneratedVariation result_;
  int index_ = 0;
  int previousActive_ = -1;
};

}  // namespace chaoreo
