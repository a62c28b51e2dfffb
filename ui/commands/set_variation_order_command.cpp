#include "ui/commands/set_variation_order_command.h"

namespace chaoreo {

SetVariationOrderCommand::SetVariationOrderCommand(Document* document, int variation,
                                                   VariationOrder before, VariationOrder after,
                                                   const QString& text)
    : document_(document),
      variation_(variation),
      before_(std::move(before)),
      after_(std::move(after)) {
  setText(text);
}

void SetVariationOrderCommand::apply(const VariationOrder& state) {
  // The order belongs to one variation: show it again if the user switched since.
  document_->setActiveVariation(variation_);
  document_->setVariationOrder(variation_, state.order, state.transitions);
  document_->setSelectedTransitions(state.selection);
}

void SetVariationOrderCommand::redo() {
  apply(after_);
}

void SetVariationOrderCommand::undo() {
  apply(before_);
}

}  // namespace chaoreo
