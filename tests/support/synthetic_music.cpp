#include "tests/support/synthetic_music.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace chaoreo::test {

namespace {

// Adds a sound made by `voice(t)` (t seconds since the hit) for `length` seconds at `when`.
template <typename Voice>
void addHit(std::vector<float>& out, int rate, double when, double length, Voice voice) {
  const auto begin = static_cast<std::size_t>(std::llround(when * rate));
  const auto n = static_cast<std::size_t>(length * rate);
  for (std::size_t i = 0; i < n && begin + i < out.size(); ++i)
    out[begin + i] += static_cast<float>(voice(static_cast<double>(i) / rate));
}

}  // namespace

SynthTrack synthesizeTrack(const SynthTrackSpec& spec) {
  SynthTrack track;
  track.spec = spec;
  const int rate = spec.sampleRate;
  track.samples.assign(static_cast<std::size_t>(spec.seconds * rate), 0.0f);
  const double endBpm = spec.endBpm > 0 ? spec.endBpm : spec.bpm;
  const auto bpmAt = [&](double t) { return spec.bpm + (endBpm - spec.bpm) * t / spec.seconds; };

  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Noise bursts for snare and hats are drawn once so every hit sounds the same.
  std::vector<double> burst(static_cast<std::size_t>(0.2 * rate));
  for (double& v : burst) v = gauss(rng);
  const auto noiseAt = [&](double t) {
    return burst[std::min(burst.size() - 1, static_cast<std::size_t>(t * rate))];
  };

  int beat = 0;
  for (double t = spec.firstBeat; t < spec.seconds - 0.1; ++beat) {
    // Midpoint rule: the interval uses the tempo halfway through it, so a ramp is followed exactly.
    double interval = 60.0 / bpmAt(t);
    interval = 60.0 / bpmAt(t + interval / 2);
    track.beatTimes.push_back(t);
    const bool downbeat = beat % 4 == 0;
    if (spec.style == SynthStyle::Click) {
      const double f = downbeat ? 1500.0 : 1000.0;
      addHit(track.samples, rate, t, 0.03,
             [&](double s) { return 0.8 * std::exp(-s / 0.006) * std::sin(kTwoPi * f * s); });
    } else {
      if (beat % 2 == 0) {  // kick: a sine falling from 150 to 50 Hz
        addHit(track.samples, rate, t, 0.25, [&](double s) {
          const double phase = kTwoPi * (50.0 * s + 100.0 * 0.03 * (1.0 - std::exp(-s / 0.03)));
          return 0.9 * std::exp(-s / 0.08) * std::sin(phase);
        });
      } else {  // snare: noise plus a 200 Hz body
        addHit(track.samples, rate, t, 0.2, [&](double s) {
          return std::exp(-s / 0.05) * (0.35 * noiseAt(s) + 0.4 * std::sin(kTwoPi * 200.0 * s));
        });
      }
      const auto hat = [&](double s) {
        // Crude high-pass: the difference of successive noise samples.
        const double d = noiseAt(s) - noiseAt(std::max(0.0, s - 1.0 / rate));
        return 0.12 * std::exp(-s / 0.015) * d;
      };
      addHit(track.samples, rate, t, 0.05, hat);
      addHit(track.samples, rate, t + spec.swing * interval, 0.05, hat);
    }
    t += interval;
  }

  if (std::isfinite(spec.noiseSnrDb)) {
    double power = 0.0;
    for (float v : track.samples) power += static_cast<double>(v) * v;
    power /= static_cast<double>(track.samples.size());
    const double sigma = std::sqrt(power / std::pow(10.0, spec.noiseSnrDb / 10.0));
    for (float& v : track.samples) v += static_cast<float>(sigma * gauss(rng));
  }
  float peak = 0.0f;
  for (float v : track.samples) peak = std::max(peak, std::abs(v));
  if (peak > 1.0f)
    for (float& v : track.samples) v /= peak;
  return track;
}

std::vector<SynthTrackSpec> beatTrackingCases() {
  std::vector<SynthTrackSpec> cases;
  for (int bpm = 60; bpm <= 180; bpm += 20)
    cases.push_back({.name = "click " + std::to_string(bpm), .bpm = static_cast<double>(bpm)});
  for (int bpm : {60, 90, 120, 150, 180})
    cases.push_back({.name = "drums " + std::to_string(bpm),
                     .style = SynthStyle::Drums,
                     .bpm = static_cast<double>(bpm)});
  cases.push_back(
      {.name = "drums 100 swing", .style = SynthStyle::Drums, .bpm = 100.0, .swing = 2.0 / 3.0});
  cases.push_back(
      {.name = "drums 140 swing", .style = SynthStyle::Drums, .bpm = 140.0, .swing = 2.0 / 3.0});
  cases.push_back({.name = "click ramp 90-130", .bpm = 90.0, .endBpm = 130.0});
  cases.push_back(
      {.name = "drums ramp 100-140", .style = SynthStyle::Drums, .bpm = 100.0, .endBpm = 140.0});
  cases.push_back({.name = "click 120 noise 0 dB", .bpm = 120.0, .noiseSnrDb = 0.0});
  cases.push_back({.name = "drums 120 noise 0 dB",
                   .style = SynthStyle::Drums,
                   .bpm = 120.0,
                   .noiseSnrDb = 0.0});
  return cases;
}

}  // namespace chaoreo::test
