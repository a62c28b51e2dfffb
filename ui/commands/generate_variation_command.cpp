#include "ui/workflow/generate_variation_command.h"

#include <QCoreApplication>

#include "ui/workflow/workflow_session.h"

namespace chaoreo {

GenerateVariationCommand::GenerateVariationCommand(WorkflowSession* session,
                                                   GeneratedVariation result)
    : session_(session), result_(std::move(result)) {
  setText(QCoreApplication::translate("GenerateVariationCommand", "Generate %1")
              .arg(QString::fromStdString(result_.variation.name)));
}

void GenerateVariationCommand::redo() {
  previousActive_ = session_->activeVariation();
  index_ = session_->variationCount();
  session_->insertVariation(index_, result_);
}

void GenerateVariationCommand::undo() {
  session_->removeVariation(index_);
  session_->setActiveVariation(previousActive_);
}

}  // namespace chaoreo
