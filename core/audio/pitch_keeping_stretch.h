#pragma once
// A sound track played faster or slower with its pitch kept (0.25x-2x, docs/music.md):
// Rubber Band's real-time stretcher, fed from the decoded samples as the output is read, so
// playback can start anywhere in a long song at once. The output is aligned with the input
// (Rubber Band's start pad fed, its start delay dropped), so output sample k plays sound time
// start + k * speed / rate: the playback clock is the number of samples the sink has played.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace RubberBand {
class RubberBandStretcher;
}

namespace chaoreo {

inline constexpr double kMinPlaybackSpeed = 0.25;
inline constexpr double kMaxPlaybackSpeed = 2.0;

class PitchKeepingStretch {
 public:
  // Plays mono `samples` (shared, not copied: a decoded song) from `startSeconds` at `speed`
  // (clamped into [kMinPlaybackSpeed, kMaxPlaybackSpeed]).
  PitchKeepingStretch(std::shared_ptr<const std::vector<float>> samples, int sampleRate,
                      double startSeconds, double speed);
  ~PitchKeepingStretch();
  PitchKeepingStretch(const PitchKeepingStretch&) = delete;
  PitchKeepingStretch& operator=(const PitchKeepingStretch&) = delete;

  double speed() const { return speed_; }
  // Fills `out` with the next output samples and returns how many; fewer than asked only at
  // the end of the sound.
  std::size_t read(std::span<float> out);
  // The sound time output sample `outputSample` plays (0 = the first read).
  double soundSecondsAt(std::int64_t outputSample) const {
    return startSeconds_ + static_cast<double>(outputSample) * speed_ / sampleRate_;
  }

 private:
  void feed();

  std::shared_ptr<const std::vector<float>> samples_;
  int sampleRate_;
  double startSeconds_;
  double speed_;
  std::unique_ptr<RubberBand::RubberBandStretcher> stretcher_;
  std::size_t next_ = 0;      // next input sample to feed
  std::size_t toDrop_ = 0;    // output samples of the start delay still to drop
  bool finished_ = false;     // the last input was fed
  std::vector<float> block_;  // feeding and dropping buffer
};

// The whole of `samples` from `startSeconds` played at `speed` (tests, offline use).
std::vector<float> stretchKeepingPitch(std::span<const float> samples, int sampleRate,
                                       double startSeconds, double speed);

}  // namespace chaoreo
