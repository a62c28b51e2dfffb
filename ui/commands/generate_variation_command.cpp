#include "ui/commands/generate_variation_command.h"

#include <QCoreApplication>

#include "ui/document/document.h"

namespace chaoreo {

GenerateVariationCommand::GenerateVariationCommand(Document* document, GeneratedVariation result)
    : document_(document), result_(std::move(result)) {
  setText(QCoreApplication::translate("GenerateVariationCommand", "Generate %1")
              .arg(QString::fromStdString(result_.variation.name)));
}

void GenerateVariationCommand::redo() {
  previousActive_ = document_->activeVariation();
  index_ = document_->variationCount();
  document_->insertVariation(index_, result_);
}

void GenerateVariationCommand::undo() {
  document_->removeVariation(index_);
  document_->setActiveVariation(previousActive_);
}

}  // namespace chaoreo
