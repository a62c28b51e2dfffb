#pragma once
// One edit of the Variation panel (a system, a/b/c, the initial condition, the perturbation,
// the mapping, the length or the jarring threshold) as an undo step. Consecutive edits of the
// same field in one gesture merge, so spinning a box through twenty values is one step; a
// value typed and committed ends the gesture, so the next one is a step of its own.

#include <QString>
#include <QUndoCommand>

#include "core/project/project.h"
#include "ui/commands/command_id.h"

namespace chaoreo {

class Document;

class EditVariationParametersCommand : public QUndoCommand {
 public:
  // `field` names what changed ("perturbation x"), for the Edit menu; edits of one field
  // with the same `gesture` merge.
  EditVariationParametersCommand(Document* document, VariationParameters before,
                                 VariationParameters after, const QString& field, int gesture = 0);

  void redo() override;
  void undo() override;
  int id() const override { return static_cast<int>(CommandId::EditVariationParameters); }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  VariationParameters before_;
  VariationParameters after_;
  QString field_;
  int gesture_;
};

}  // namespace chaoreo
