#pragma once
// Replaces a variation's order and scored transitions (its selected transitions moved onto the
// beats), keeping its length and fills; undo puts the old order back. Each side carries the
// selection that goes with it, so the moved transitions stay selected.

#include <QUndoCommand>
#include <vector>

#include "ui/document/document.h"

namespace chaoreo {

struct VariationOrder {
  std::vector<int> order;
  std::vector<ProjectTransition> transitions;
  std::vector<int> selection;  // output frames of selected transitions
};

class SetVariationOrderCommand : public QUndoCommand {
 public:
  // Requires a valid `variation` and orders of its length.
  SetVariationOrderCommand(Document* document, int variation, VariationOrder before,
                           VariationOrder after, const QString& text);

  void redo() override;
  void undo() override;

 private:
  void apply(const VariationOrder& state);

  Document* document_;
  int variation_;
  VariationOrder before_;
  VariationOrder after_;
};

}  // namespace chaoreo
