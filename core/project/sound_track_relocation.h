#pragma once
// A project whose music file moved or went missing (docs/music.md). Nothing of the sound track
// is lost meanwhile: its beats, offset and "1" are in the project; only playback and the
// waveform wait for the file.

#include <filesystem>
#include <optional>
#include <string>

#include "core/project/project.h"

namespace chaoreo {

// The sound track's file when it does not exist (or is not a regular file); nullopt when there
// is no sound track or its file is there.
std::optional<std::filesystem::path> missingSoundTrack(const Project& project);

// Points the sound track at `newPath`. Throws std::logic_error without a sound track and
// std::invalid_argument if `newPath` is not an existing regular file.
void relocateSoundTrack(Project& project, const std::filesystem::path& newPath);

// Whether a file of `durationSeconds` can stand for the track: within 0.5 s of the duration
// recorded when it was added (0 = not recorded). A sentence naming the difference, or nullopt.
std::optional<std::string> relocatedSoundTrackMismatch(const ProjectSoundTrack& expected,
                                                       double durationSeconds);

}  // namespace chaoreo
