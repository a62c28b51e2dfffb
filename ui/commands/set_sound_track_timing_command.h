#pragma once
// Moves the music against the dance: the sound time at frame 0 (dragging a count "1" along
// the timeline) and which beat is count 1 ("Make This Beat the 1"). Consecutive changes while
// dragging merge into one undo step until the drag ends (open = false).

#include <QUndoCommand>

#include "ui/commands/command_id.h"
#include "ui/document/document.h"

namespace chaoreo {

class SetSoundTrackTimingCommand : public QUndoCommand {
 public:
  // Requires document->soundTrack(). `open`: part of a drag still in progress.
  SetSoundTrackTimingCommand(Document* document, double offsetSeconds, int oneBeat,
                             bool open = false);

  void redo() override;
  void undo() override;
  int id() const override { return static_cast<int>(CommandId::SetSoundTrackTiming); }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  struct Timing {
    double offsetSeconds = 0.0;
    int oneBeat = 0;
    bool operator==(const Timing&) const = default;
  };

  Document* document_;
  Timing before_;
  Timing after_;
  bool open_;
};

}  // namespace chaoreo
