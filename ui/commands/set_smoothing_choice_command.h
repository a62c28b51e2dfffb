#pragma once
// One edit of the smoothing controls (the fill length, its unit, keep-length or insert) as an
// undo step. Spinning the length through many values merges into one step while only the
// value changes; a change of unit or mode is a step of its own.

#include <QUndoCommand>

#include "core/variation/smoothing_choice.h"
#include "ui/commands/command_id.h"

namespace chaoreo {

class Document;

class SetSmoothingChoiceCommand : public QUndoCommand {
 public:
  SetSmoothingChoiceCommand(Document* document, SmoothingChoice after);

  void redo() override;
  void undo() override;
  int id() const override { return static_cast<int>(CommandId::SetSmoothingChoice); }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  SmoothingChoice before_;
  SmoothingChoice after_;
};

}  // namespace chaoreo
