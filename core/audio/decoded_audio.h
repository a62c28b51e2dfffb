#pragma once
// A decoded sound file: its samples mixed down to one channel, and what the file said about
// itself. Chaoreo only analyses and draws the sound (beats, waveform), so mono float is enough;
// playback in the editor streams the file itself through Qt Multimedia.

#include <cstdint>
#include <string>
#include <vector>

namespace chaoreo {

struct AudioFileInfo {
  std::string path;
  std::string format;    // container, as libsndfile names it: "WAV (Microsoft)", "MPEG-1/2 Audio"
  std::string encoding;  // sample encoding: "Signed 16 bit PCM", "Vorbis", "MPEG Layer III"
  int sampleRate = 0;
  int channels = 0;
  std::int64_t frames = 0;  // as the header declares (an estimate for some MP3s)

  double durationSeconds() const {
    return sampleRate > 0 ? static_cast<double>(frames) / sampleRate : 0.0;
  }
};

struct DecodedAudio {
  AudioFileInfo info;
  int sampleRate = 0;
  std::vector<float> samples;  // mono: the mean of the channels, in [-1, 1]

  double durationSeconds() const {
    return sampleRate > 0 ? static_cast<double>(samples.size()) / sampleRate : 0.0;
  }
};

}  // namespace chaoreo
