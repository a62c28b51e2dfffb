#pragma once
// Gives the project a sound track, replaces it, or removes it (File > Open Sound Track, a
// dropped sound file, --audio); undo brings the previous one back, waveform included.

#include <QUndoCommand>
#include <optional>

#include "ui/document/document.h"

namespace chaoreo {

class SetSoundTrackCommand : public QUndoCommand {
 public:
  // `track`: the new one, or nullopt to remove the current one.
  SetSoundTrackCommand(Document* document, std::optional<SoundTrack> track);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  std::optional<SoundTrack> before_;
  std::optional<SoundTrack> after_;
};

}  // namespace chaoreo
