#include "ui/commands/set_sound_track_command.h"

#include <QCoreApplication>

namespace chaoreo {

SetSoundTrackCommand::SetSoundTrackCommand(Document* document, std::optional<SoundTrack> track)
    : document_(document), after_(std::move(track)) {
  if (const SoundTrack* current = document_->soundTrack()) before_ = *current;
  setText(after_ ? QCoreApplication::translate("Commands", "Open Sound Track \"%1\"")
                       .arg(QString::fromStdString(after_->saved.path.filename().string()))
                 : QCoreApplication::translate("Commands", "Remove Sound Track"));
}

void SetSoundTrackCommand::redo() {
  document_->setSoundTrack(after_);
}

void SetSoundTrackCommand::undo() {
  document_->setSoundTrack(before_);
}

}  // namespace chaoreo
