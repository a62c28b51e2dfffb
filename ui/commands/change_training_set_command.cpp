#include "ui/commands/change_training_set_command.h"

#include <QCoreApplication>

namespace chaoreo {

ChangeTrainingSetCommand::ChangeTrainingSetCommand(Document* document, int clipIndex, bool training)
    : document_(document), clipIndex_(clipIndex), training_(training) {
  const QString name = QString::fromStdString(document->clip(clipIndex).clip->name);
  setText(training
              ? QCoreApplication::translate("Commands", "Use \"%1\" for Training").arg(name)
              : QCoreApplication::translate("Commands", "Leave \"%1\" out of Training").arg(name));
}

}  // namespace chaoreo
