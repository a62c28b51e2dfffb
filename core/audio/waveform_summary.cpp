#include "core/audio/waveform_summary.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {

WaveformSummary WaveformSummary::build(std::span<const float> samples, int sampleRate,
                                       const Progress& progress) {
  WaveformSummary s;
  s.sampleRate_ = sampleRate;
  s.sampleCount_ = samples.size();
  if (samples.empty() || sampleRate <= 0) return s;
  progress.report(0.0, "waveform");

  std::vector<MinMax> base((samples.size() + kBaseBucket - 1) / kBaseBucket);
  constexpr std::size_t kCheckEvery = std::size_t{1} << 16;  // buckets: ~1M samples, ~1 ms
  for (std::size_t b = 0; b < base.size(); ++b) {
    if (b % kCheckEvery == 0) {
      progress.check();
      progress.report(0.9 * static_cast<double>(b) / static_cast<double>(base.size()), "waveform");
    }
    const std::size_t begin = b * kBaseBucket;
    const std::size_t end = std::min(samples.size(), begin + kBaseBucket);
    float lo = samples[begin];
    float hi = samples[begin];
    for (std::size_t i = begin + 1; i < end; ++i) {
      lo = std::min(lo, samples[i]);
      hi = std::max(hi, samples[i]);
    }
    base[b] = {lo, hi};
  }
  s.levels_.push_back(std::move(base));
  while (s.levels_.back().size() > 1) {
    const std::vector<MinMax>& fine = s.levels_.back();
    std::vector<MinMax> coarse((fine.size() + 1) / 2);
    for (std::size_t i = 0; i < coarse.size(); ++i) {
      const MinMax a = fine[2 * i];
      const MinMax b = 2 * i + 1 < fine.size() ? fine[2 * i + 1] : a;
      coarse[i] = {std::min(a.min, b.min), std::max(a.max, b.max)};
    }
    s.levels_.push_back(std::move(coarse));
  }
  progress.report(1.0, "waveform");
  return s;
}

std::vector<MinMax> WaveformSummary::envelope(double beginSeconds, double endSeconds,
                                              int columns) const {
  std::vector<MinMax> out(static_cast<std::size_t>(std::max(columns, 0)));
  if (empty() || columns <= 0 || !(endSeconds > beginSeconds)) return out;
  const double samplesPerColumn = (endSeconds - beginSeconds) * sampleRate_ / columns;
  // The coarsest level with at least two buckets per column: few buckets to scan, and a column
  // boundary is off by less than half a column's time.
  int level = 0;
  while (level + 1 < levelCount() &&
         static_cast<double>(kBaseBucket << (level + 1)) * 2.0 <= samplesPerColumn)
    ++level;
  const std::span<const MinMax> buckets = this->level(level);
  const double bucketSamples = static_cast<double>(kBaseBucket << level);
  const double total = static_cast<double>(sampleCount_);
  for (int c = 0; c < columns; ++c) {
    const double s0 = beginSeconds * sampleRate_ + c * samplesPerColumn;
    const double s1 = s0 + samplesPerColumn;
    if (s1 <= 0.0 || s0 >= total) continue;
    const auto b0 = static_cast<std::size_t>(std::max(0.0, std::floor(s0 / bucketSamples)));
    auto b1 = static_cast<std::size_t>(std::ceil(std::min(s1, total) / bucketSamples));
    b1 = std::clamp<std::size_t>(b1, b0 + 1, buckets.size());
    MinMax m = buckets[b0];
    for (std::size_t b = b0 + 1; b < b1; ++b) {
      m.min = std::min(m.min, buckets[b].min);
      m.max = std::max(m.max, buckets[b].max);
    }
    out[static_cast<std::size_t>(c)] = m;
  }
  return out;
}

}  // namespace chaoreo
