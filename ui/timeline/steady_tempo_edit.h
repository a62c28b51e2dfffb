#pragma once
// A typed or tapped tempo for the sound track: its beats replaced by a steady grid at that
// tempo (core/audio/steady_beats.h), the "1" kept where it is, as one undoable edit. For
// music whose beats aubio missed; Open Sound Track again finds them afresh.

#include <string>

namespace chaoreo {

class Document;

// Pushes the edit; does nothing without a sound track or with bpm <= 0. `source` is the
// project's beatSource: "typed" or "tapped".
void setSteadyTempo(Document* document, double bpm, const std::string& source);

}  // namespace chaoreo
