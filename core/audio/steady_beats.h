#pragma once
// Beats at one steady tempo, for music whose beats the tracker missed (a ramp, an octave
// error, a rubato intro): the user types the tempo or taps it, and the counts follow it. The
// "1" stays where it is; only the spacing of the beats changes (docs/music.md).

#include <vector>

#include "core/audio/beat_grid.h"

namespace chaoreo {

// Beats every 60 / bpm seconds through [0, durationSeconds] of the sound, one of them at
// `anchorSeconds` (the current "1"), which becomes `oneBeat`; the offset is kept.
// Requires bpm > 0 and durationSeconds > 0; an anchor outside the sound is allowed.
BeatGrid steadyBeats(double anchorSeconds, double bpm, double durationSeconds,
                     double offsetSeconds);

// A tempo from taps (seconds of each tap, increasing): 60 / the median interval of the taps
// since the last pause longer than `resetSeconds`; 0 with fewer than 4 such taps (three
// intervals: one tap is no tempo, two taps are a guess).
double tappedTempo(const std::vector<double>& tapSeconds, double resetSeconds = 2.0);

}  // namespace chaoreo
