#include "ui/commands/set_sound_track_timing_command.h"

#include <QCoreApplication>

namespace chaoreo {

SetSoundTrackTimingCommand::SetSoundTrackTimingCommand(Document* document, double offsetSeconds,
                                                       int oneBeat, bool open)
    : document_(document), after_{offsetSeconds, oneBeat}, open_(open) {
  const ProjectSoundTrack& saved = document_->soundTrack()->saved;
  before_ = {saved.offsetSeconds, saved.oneBeat};
  setText(QCoreApplication::translate(
      "Commands", before_.oneBeat == after_.oneBeat ? "Move the Music" : "Set the Count \"1\""));
  // A drag that ends where it began leaves no undo step.
  setObsolete(before_ == after_ && !open_);
}

void SetSoundTrackTimingCommand::redo() {
  document_->setSoundTrackTiming(after_.offsetSeconds, after_.oneBeat);
}

void SetSoundTrackTimingCommand::undo() {
  document_->setSoundTrackTiming(before_.offsetSeconds, before_.oneBeat);
}

bool SetSoundTrackTimingCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const SetSoundTrackTimingCommand*>(other);
  if (!open_) return false;
  after_ = next->after_;
  open_ = next->open_;
  setObsolete(before_ == after_ && !open_);
  return true;
}

}  // namespace chaoreo
