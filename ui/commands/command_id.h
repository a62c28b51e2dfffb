#pragma once
// The ids of the editor's mergeable undo commands (QUndoCommand::id()): consecutive commands
// with the same id are offered to mergeWith(). One list, so no two kinds share an id. Commands
// that never merge keep Qt's default -1.

namespace chaoreo {

enum class CommandId : int {
  ChangePlayRange = 1,          // a play-range handle being dragged
  EditVariationParameters = 2,  // one Variation-panel field being spun
  SetSoundTrackTiming = 3,      // the count "1" being dragged along the timeline
  SetSmoothingChoice = 4,       // the fill length being spun
};

}  // namespace chaoreo
