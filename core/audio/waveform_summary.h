#pragma once
// What the timeline draws of a sound: for every column of pixels, the lowest and highest sample
// in the time it covers. A pyramid of min/max buckets (16 samples, then 32, 64, ... up to one
// bucket for the whole sound) answers any zoom with a few buckets per column, so drawing costs
// the same whether a column holds 10 ms or 10 s. Built once after decoding, off the GUI thread;
// about 2 * 8 / 16 = 1 byte per sample.

#include <cstddef>
#include <span>
#include <vector>

#include "core/util/progress.h"

namespace chaoreo {

struct MinMax {
  float min = 0.0f;
  float max = 0.0f;
};

class WaveformSummary {
 public:
  static constexpr int kBaseBucket = 16;  // samples per bucket of level 0

  WaveformSummary() = default;
  // Progress stage "waveform"; throws Cancelled.
  static WaveformSummary build(std::span<const float> samples, int sampleRate,
                               const Progress& progress = {});

  bool empty() const { return levels_.empty(); }
  int sampleRate() const { return sampleRate_; }
  std::size_t sampleCount() const { return sampleCount_; }
  double durationSeconds() const {
    return sampleRate_ > 0 ? static_cast<double>(sampleCount_) / sampleRate_ : 0.0;
  }
  int levelCount() const { return static_cast<int>(levels_.size()); }
  std::span<const MinMax> level(int i) const { return levels_[static_cast<std::size_t>(i)]; }

  // `columns` columns spanning [begin, end) seconds; a column outside the sound is {0, 0}.
  // A column narrower than a level-0 bucket shows that bucket (0.36 ms at 44.1 kHz).
  std::vector<MinMax> envelope(double beginSeconds, double endSeconds, int columns) const;

 private:
  int sampleRate_ = 0;
  std::size_t sampleCount_ = 0;
  std::vector<std::vector<MinMax>> levels_;  // level k: buckets of kBaseBucket << k samples
};

}  // namespace chaoreo
