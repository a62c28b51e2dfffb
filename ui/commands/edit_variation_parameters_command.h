#pragma once
// One edit of the Variation panel (a system, a/b/c, the initial condition, the perturbation,
// the mapping, the length or the jarring threshold) as an undo step. Consecutive edits of the
// same field merge, so spinning a box through twenty values is one step.

#include <QString>
#include <QUndoCommand>

#include "core/project/project.h"
#include "ui/commands/command_id.h"

namespace chaoreo {

class Document;

class EditVariationParametersCommand : public QUndoCommand {
 public:
  // `field` names what changed ("perturbation x"), for the Edit menu; edits of one field merge.
  EditVariationParametersCommand(Document* document, VariationParameters before,
                                 VariationParameters after, const QString& field);

  void redo() override;
  void undo() override;
  int id() const override { return static_cast<int>(CommandId::EditVariationParameters); }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  VariationParameters before_;
  VariationParameters after_;
  QString field_;
};

}  // namespace chaoreo
