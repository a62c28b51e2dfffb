#include "core/audio/beat_tracking.h"

#include <aubio/aubio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace chaoreo {

std::optional<std::string> BeatTrackingSettings::validate() const {
  const auto powerOfTwo = [](int v) { return v > 0 && (v & (v - 1)) == 0; };
  if (!powerOfTwo(windowSize) || windowSize < 256 || windowSize > 8192)
    return fmt::format("beat tracking window {} must be a power of two in 256..8192", windowSize);
  // At most 16 onset values per window: the work grows with window / hop, and 8192 / 32 took
  // 3 s of CPU per 10 s of sound (18 minutes for the hour a sound may last, docs/limits.md);
  // 16 per window is 0.2-0.3 s per 10 s whatever the window, the default (1024 / 256) 0.08 s.
  const int smallestHop = std::max(32, windowSize / 16);
  if (hopSize < smallestHop || hopSize > windowSize)
    return fmt::format(
        "beat tracking hop {} must be in {}..window ({}) (at most 16 onset values "
        "per window)",
        hopSize, smallestHop, windowSize);
  return std::nullopt;
}

namespace {

struct TempoDeleter {
  void operator()(aubio_tempo_t* t) const { del_aubio_tempo(t); }
};
struct FvecDeleter {
  void operator()(fvec_t* v) const { del_fvec(v); }
};

}  // namespace

BeatAnalysis trackBeats(std::span<const float> samples, int sampleRate,
                        const BeatTrackingSettings& settings, const Progress& progress) {
  if (auto problem = settings.validate()) throw std::invalid_argument(*problem);
  if (sampleRate < 1000)
    throw std::invalid_argument(fmt::format("sample rate {} Hz is too low", sampleRate));
  const auto hop = static_cast<uint_t>(settings.hopSize);
  std::unique_ptr<aubio_tempo_t, TempoDeleter> tempo(new_aubio_tempo(
      "default", static_cast<uint_t>(settings.windowSize), hop, static_cast<uint_t>(sampleRate)));
  if (!tempo) throw std::runtime_error("aubio could not create its beat tracker");
  std::unique_ptr<fvec_t, FvecDeleter> in(new_fvec(hop));
  // aubio writes out[1] on silence; its own tools allocate two.
  std::unique_ptr<fvec_t, FvecDeleter> out(new_fvec(2));
  uint_t lastBeat = aubio_tempo_get_last(tempo.get());

  BeatAnalysis result;
  result.durationSeconds = static_cast<double>(samples.size()) / sampleRate;
  const std::size_t hops = (samples.size() + hop - 1) / hop;
  for (std::size_t h = 0; h < hops; ++h) {
    if (h % 512 == 0) {
      progress.check();
      progress.report(static_cast<double>(h) / static_cast<double>(hops), "beats");
    }
    const std::size_t begin = h * hop;
    const std::size_t n = std::min<std::size_t>(hop, samples.size() - begin);
    std::copy_n(samples.begin() + static_cast<std::ptrdiff_t>(begin), n, in->data);
    std::fill(in->data + n, in->data + hop, 0.0f);
    aubio_tempo_do(tempo.get(), in.get(), out.get());
    // A beat moves aubio's last-beat position. out[0] is the beat's fraction of the hop, which
    // is 0 for a beat falling exactly on a hop boundary, so it cannot be the test.
    if (aubio_tempo_get_last(tempo.get()) != lastBeat) {
      lastBeat = aubio_tempo_get_last(tempo.get());
      const double t = aubio_tempo_get_last_s(tempo.get());
      if (t >= 0.0 && (result.beatTimes.empty() || t > result.beatTimes.back()))
        result.beatTimes.push_back(t);
    }
  }
  const float floor = static_cast<float>(std::pow(10.0, settings.silenceDb / 20.0));
  const auto window = static_cast<std::ptrdiff_t>(0.1 * sampleRate);
  std::erase_if(result.beatTimes, [&](double t) {
    const auto centre = static_cast<std::ptrdiff_t>(t * sampleRate);
    const auto size = static_cast<std::ptrdiff_t>(samples.size());
    const auto from = std::clamp<std::ptrdiff_t>(centre - window, 0, size);
    const auto to = std::clamp<std::ptrdiff_t>(centre + window, 0, size);
    return std::none_of(samples.begin() + from, samples.begin() + to,
                        [&](float v) { return std::abs(v) > floor; });
  });
  result.aubioTempoBpm = aubio_tempo_get_bpm(tempo.get());
  result.confidence = std::clamp<double>(aubio_tempo_get_confidence(tempo.get()), 0.0, 1.0);
  if (result.beatTimes.size() >= 2) {
    std::vector<double> intervals;
    for (std::size_t i = 1; i < result.beatTimes.size(); ++i)
      intervals.push_back(result.beatTimes[i] - result.beatTimes[i - 1]);
    std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
    result.tempoBpm = 60.0 / intervals[intervals.size() / 2];
  }
  progress.report(1.0, "beats");
  return result;
}

}  // namespace chaoreo
