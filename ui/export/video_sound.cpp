#include "ui/export/video_sound.h"

#include <filesystem>

#include "ui/document/document.h"

namespace chaoreo {

VideoSound videoSoundOf(const Document& document, PlayRange exported) {
  const SoundTrack* track = document.soundTrack();
  if (!track || !std::filesystem::is_regular_file(track->saved.path)) return {};
  return {QString::fromStdString(track->saved.path.string()),
          track->saved.offsetSeconds + exported.in * document.frameTime()};
}

}  // namespace chaoreo
