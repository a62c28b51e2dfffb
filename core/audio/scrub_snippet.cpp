#include "core/audio/scrub_snippet.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chaoreo {

std::vector<float> scrubSnippet(std::span<const float> samples, int sampleRate, double soundSeconds,
                                const ScrubSnippetSettings& settings) {
  if (sampleRate <= 0 || soundSeconds < 0.0) return {};
  const auto begin = static_cast<std::size_t>(std::llround(soundSeconds * sampleRate));
  if (begin >= samples.size()) return {};
  const auto length =
      std::min(static_cast<std::size_t>(std::llround(settings.seconds * sampleRate)),
               samples.size() - begin);
  std::vector<float> out(samples.begin() + static_cast<std::ptrdiff_t>(begin),
                         samples.begin() + static_cast<std::ptrdiff_t>(begin + length));
  const std::size_t fade = std::min(
      static_cast<std::size_t>(std::llround(settings.fadeSeconds * sampleRate)), length / 2);
  for (std::size_t i = 0; i < fade; ++i) {
    const auto gain = static_cast<float>(0.5 - 0.5 * std::cos(std::numbers::pi * (i + 0.5) / fade));
    out[i] *= gain;
    out[length - 1 - i] *= gain;
  }
  return out;
}

std::optional<double> ScrubThrottle::moved(double wallSeconds, double soundSeconds) {
  if (last_ && (wallSeconds - last_->wall < settings_.minInterval || soundSeconds == last_->sound))
    return std::nullopt;
  last_ = Played{wallSeconds, soundSeconds};
  return soundSeconds;
}

}  // namespace chaoreo
