#include "ui/commands/set_capture_rate_command.h"

#include <QCoreApplication>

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

}  // namespace chaoreo
