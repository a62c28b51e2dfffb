#pragma once
// The project's music as the Document holds it: what the project file saves (the file, its
// offset against frame 0, the beats and which one is the "1"; core/project/project.h) and,
// once the file has been decoded off the GUI thread, its waveform. The waveform travels with
// the track (an undone Open Sound Track brings the previous one back at once); it is null
// while decoding and when the file is missing — the beats and counts are in the project
// regardless (docs/music.md).

#include <memory>
#include <optional>

#include "core/audio/beat_grid.h"
#include "core/audio/waveform_summary.h"
#include "core/project/project.h"

namespace chaoreo {

struct SoundTrack {
  ProjectSoundTrack saved;  // path absolute
  std::shared_ptr<const WaveformSummary> waveform;

  BeatGrid beatGrid() const { return {saved.beats, saved.offsetSeconds, saved.oneBeat}; }
};

}  // namespace chaoreo
