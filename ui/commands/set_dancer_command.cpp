#include "ui/commands/set_dancer_command.h"

#include <QCoreApplication>
#include <QUndoStack>

namespace chaoreo {

SetDancerCommand::SetDancerCommand(Document* document, int clipIndex, ProjectDancer dancer)
    : document_(document),
      clipIndex_(clipIndex),
      dancer_(std::move(dancer)),
      previous_(document->dancer(clipIndex)) {
  const QString clip = QString::fromStdString(document->clip(clipIndex).clip->name);
  if (dancer_.name != previous_.name) {
    setText(
        dancer_.name.empty()
            ? QCoreApplication::translate("Commands", "Clear the dancer's name of \"%1\"").arg(clip)
            : QCoreApplication::translate("Commands", "Name the dancer of \"%1\" %2")
                  .arg(clip, QString::fromStdString(dancer_.name)));
  } else {
    setText(QCoreApplication::translate("Commands", "Colour the dancer of \"%1\"").arg(clip));
  }
}

bool pushDancerEdit(Document* document, int clipIndex, ProjectDancer dancer) {
  if (clipIndex < 0 || clipIndex >= document->clipCount() || document->isDerived(clipIndex)) {
    return false;
  }
  if (dancerProblem(dancer) || dancer == document->dancer(clipIndex)) return false;
  document->undoStack()->push(new SetDancerCommand(document, clipIndex, std::move(dancer)));
  return true;
}

}  // namespace chaoreo
