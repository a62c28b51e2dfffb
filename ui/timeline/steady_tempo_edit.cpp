#include "ui/timeline/steady_tempo_edit.h"

#include <QCoreApplication>
#include <algorithm>

#include "core/audio/steady_beats.h"
#include "ui/commands/set_sound_track_command.h"
#include "ui/document/document.h"

namespace chaoreo {

void setSteadyTempo(Document* document, double bpm, const std::string& source) {
  const SoundTrack* track = document->soundTrack();
  if (!track || !(bpm > 0.0)) return;
  const ProjectSoundTrack& saved = track->saved;
  // The "1" stays: the beat that is count 1 now, or the sound at frame 0 without beats.
  const double anchor = saved.beats.empty()
                            ? saved.offsetSeconds
                            : saved.beats[static_cast<std::size_t>(std::clamp<int>(
                                  saved.oneBeat, 0, static_cast<int>(saved.beats.size()) - 1))];
  double duration = saved.durationSeconds;
  if (!(duration > 0.0) && track->waveform) duration = track->waveform->durationSeconds();
  if (!(duration > 0.0) && !saved.beats.empty()) duration = saved.beats.back();
  const BeatGrid grid = steadyBeats(anchor, bpm, duration, saved.offsetSeconds);
  SoundTrack changed = *track;
  changed.saved.beats = grid.beatTimes;
  changed.saved.oneBeat = grid.oneBeat;
  changed.saved.tempoBpm = bpm;
  changed.saved.beatSource = source;
  auto* command = new SetSoundTrackCommand(document, std::move(changed));
  command->setText(QCoreApplication::translate("Commands", "Set the Tempo to %1 bpm").arg(bpm));
  document->undoStack()->push(command);
}

}  // namespace chaoreo
