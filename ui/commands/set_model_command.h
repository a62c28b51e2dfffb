#pragma once
// Training or loading a grammar replaces the session's model; undo puts the previous one
// (possibly none) back. Models are shared and immutable, so both are kept by pointer.

#include <QString>
#include <QUndoCommand>
#include <memory>

#include "core/grammar/grammar_model.h"

namespace chaoreo {

class WorkflowSession;

class SetModelCommand : public QUndoCommand {
 public:
  SetModelCommand(WorkflowSession* session, std::shared_ptr<const GrammarModel> model,
                  const QString& text);

  void redo() override;
  void undo() override;

 private:
  WorkflowSession* session_;
  std::shared_ptr<const GrammarModel> model_;
  std::shared_ptr<const GrammarModel> previous_;
};

}  // namespace chaoreo
