#pragma once
// "Generate variation": adds a variation computed once, before the command is pushed, and
// kept in the command, so redo does not recompute it.

#include <QUndoCommand>

#include "core/project/variation_generation.h"

namespace chaoreo {

class WorkflowSession;

class GenerateVariationCommand : public QUndoCommand {
 public:
  GenerateVariationCommand(WorkflowSession* session, GeneratedVariation result);

  void redo() override;
  void undo() override;

 private:
  WorkflowSession* session_;
  GeneratedVariation result_;
  int index_ = 0;
  int previousActive_ = -1;
};

}  // namespace chaoreo
