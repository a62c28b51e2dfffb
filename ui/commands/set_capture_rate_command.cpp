#include "ui/commands/set_capture_rate_command.h"

#include <QCoreApplication>
#include <QUndoStack>
#include <cmath>

namespace chaoreo {

SetCaptureRateCommand::SetCaptureRateCommand(Document* document, int clipIndex,
                                             double framesPerSecond)
    : document_(document),
      clipIndex_(clipIndex),
      rate_(framesPerSecond),
      previous_(document->captureRateOverride(clipIndex)) {
  const QString name = QString::fromStdString(document->clip(clipIndex).clip->name);
  setText(
      framesPerSecond > 0
          ? QCoreApplication::translate("Commands", "Play \"%1\" at %2 fps")
                .arg(name)
                .arg(framesPerSecond, 0, 'g', 6)
          : QCoreApplication::translate("Commands", "Play \"%1\" at its header's rate").arg(name));
}

bool pushCaptureRateEdit(Document* document, int clipIndex, double framesPerSecond) {
  if (clipIndex < 0 || clipIndex >= document->clipCount() || document->isDerived(clipIndex)) {
    return false;
  }
  const double header = document->headerFramesPerSecond(clipIndex);
  if (framesPerSecond > 0.0 && std::abs(framesPerSecond - header) < 0.005) framesPerSecond = 0.0;
  if (framesPerSecond == document->captureRateOverride(clipIndex)) return false;
  document->undoStack()->push(new SetCaptureRateCommand(document, clipIndex, framesPerSecond));
  return true;
}

}  // namespace chaoreo
