#pragma once
// "Generate variation": adds a variation computed once, before the command is pushed, and
// kept in the command, so redo does not recompute it; or replaces one (its fills with it),
// keeping the replaced variation for undo.

#include <QUndoCommand>

#include "core/variation/variation_generation.h"

namespace chaoreo {

class Document;

class GenerateVariationCommand : public QUndoCommand {
 public:
  // `replacing` < 0 adds the variation after the others.
  GenerateVariationCommand(Document* document, GeneratedVariation result, int replacing = -1);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  GeneratedVariation result_;
  int replacing_;
  GeneratedVariation replaced_;
  int index_ = 0;
  int previousActive_ = -1;
};

}  // namespace chaoreo
