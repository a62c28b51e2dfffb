#pragma once
// The sound a video of the shown clip carries: the project's sound track, started where the
// editor's playback would be at the first exported frame, so the video plays as the editor
// does. No sound (an empty file) without a track or when its file is missing.

#include <QString>

#include "ui/document/play_range.h"

namespace chaoreo {

class Document;

struct VideoSound {
  QString file;               // empty: a silent video
  double startSeconds = 0.0;  // time in the sound at the first exported frame (may be < 0)
};

VideoSound videoSoundOf(const Document& document, PlayRange exported);

}  // namespace chaoreo
