#include "core/project/sound_track_relocation.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace chaoreo {

namespace fs = std::filesystem;

std::optional<fs::path> missingSoundTrack(const Project& project) {
  if (!project.soundTrack) return std::nullopt;
  std::error_code ec;
  if (fs::is_regular_file(project.soundTrack->path, ec)) return std::nullopt;
  return project.soundTrack->path;
}

void relocateSoundTrack(Project& project, const fs::path& newPath) {
  if (!project.soundTrack) throw std::logic_error("relocateSoundTrack: the project has no music");
  std::error_code ec;
  if (!fs::is_regular_file(newPath, ec))
    throw std::invalid_argument(newPath.string() + ": not an existing file");
  project.soundTrack->path = fs::absolute(newPath).lexically_normal();
}

std::optional<std::string> relocatedSoundTrackMismatch(const ProjectSoundTrack& expected,
                                                       double durationSeconds) {
  if (expected.durationSeconds <= 0.0) return std::nullopt;
  if (std::abs(expected.durationSeconds - durationSeconds) <= 0.5) return std::nullopt;
  return fmt::format("the music was {:.1f} s long; this file is {:.1f} s", expected.durationSeconds,
                     durationSeconds);
}

}  // namespace chaoreo
