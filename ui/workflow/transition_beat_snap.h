#pragma once
// Snap Selected Transitions to Beats (docs/music.md): the active variation's selected seams
// move to the nearest beat of the sound track, as one undoable edit. The beats are the
// music's as the timeline shows them over the variation (its played frames, fills included),
// mapped back to the variation's own output frames; a transition moves at most one beat and
// never onto a neighbour, past the source's ends or into an accepted fill
// (core/variation/transition_snapping.h).

#include <QString>
#include <QUndoCommand>
#include <memory>

namespace chaoreo {

class Document;

struct TransitionBeatSnap {
  std::unique_ptr<QUndoCommand> command;  // null when nothing moves
  // What happened, for the status bar: "3 transitions moved onto beats; 1 already on a beat;
  // 1 kept (the source ends there)".
  QString summary;
};

TransitionBeatSnap snapSelectedTransitionsToBeats(Document& document);

}  // namespace chaoreo
