#include "ui/commands/generate_variation_command.h"

#include <QCoreApplication>

#include "ui/document/document.h"

namespace chaoreo {

GenerateVariationCommand::GenerateVariationCommand(Document* document, GeneratedVariation result,
                                                   int replacing)
    : document_(document), result_(std::move(result)), replacing_(replacing) {
  setText(QCoreApplication::translate("GenerateVariationCommand",
                                      replacing_ < 0 ? "Generate %1" : "Replace %1")
              .arg(QString::fromStdString(result_.variation.name)));
}

void GenerateVariationCommand::redo() {
  previousActive_ = document_->activeVariation();
  if (replacing_ >= 0) {
    replaced_ = document_->variation(replacing_);
    document_->removeVariation(replacing_);
    index_ = replacing_;
  } else {
    index_ = document_->variationCount();
  }
  document_->insertVariation(index_, result_);
}

void GenerateVariationCommand::undo() {
  document_->removeVariation(index_);
  if (replacing_ >= 0) document_->insertVariation(index_, replaced_);
  document_->setActiveVariation(previousActive_);
}

}  // namespace chaoreo
