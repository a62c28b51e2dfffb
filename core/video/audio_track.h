#pragma once
// The sound track of an exported video: decodes a sound file (anything libavformat reads),
// resamples it to 48 kHz stereo and encodes it as AAC into an MP4 being written. Used by
// Mp4Writer, which calls writeUntil() as video frames go in so the two streams interleave.

#include <filesystem>
#include <memory>

struct AVFormatContext;

namespace chaoreo {

class AudioTrackEncoder {
 public:
  // Opens `soundFile` and adds an AAC stream to `output` (before its header is written).
  // `startSeconds` is the time in the sound that plays with the video's first frame.
  // Throws FileError naming the sound file when it cannot be read.
  AudioTrackEncoder(const std::filesystem::path& soundFile, double startSeconds,
                    AVFormatContext& output);
  ~AudioTrackEncoder();
  AudioTrackEncoder(const AudioTrackEncoder&) = delete;
  AudioTrackEncoder& operator=(const AudioTrackEncoder&) = delete;

  // Encodes the sound up to `seconds` of video time (silence past the sound's end is not
  // added: the track just ends). Call with the video's length last; that call flushes.
  void writeUntil(double seconds, bool last = false);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace chaoreo
