#include "core/audio/pitch_keeping_stretch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace chaoreo {
namespace {

constexpr int kRate = 44100;

std::vector<float> sine(double hz, double seconds) {
  std::vector<float> s(static_cast<std::size_t>(seconds * kRate));
  for (std::size_t i = 0; i < s.size(); ++i)
    s[i] = 0.5f * static_cast<float>(std::sin(2.0 * std::numbers::pi * hz * i / kRate));
  return s;
}

// Frequency from the upward zero crossings in [from, to) seconds.
double frequency(const std::vector<float>& s, double from, double to) {
  const auto a = static_cast<std::size_t>(from * kRate), b = static_cast<std::size_t>(to * kRate);
  std::size_t first = 0, last = 0, crossings = 0;
  for (std::size_t i = a + 1; i < b && i < s.size(); ++i) {
    if (s[i - 1] < 0.0f && s[i] >= 0.0f) {
      if (crossings == 0) first = i;
      last = i;
      ++crossings;
    }
  }
  return crossings < 2 ? 0.0 : (crossings - 1) * static_cast<double>(kRate) / (last - first);
}

// The pitch stays at 440 Hz at every speed (a resampler would give 440 x speed), and the
// length is the input's over the speed.
TEST(PitchKeepingStretch, KeepsThePitchAndScalesTheLength) {
  const std::vector<float> tone = sine(440.0, 3.0);
  for (const double speed : {0.25, 0.5, 1.0, 1.5, 2.0}) {
    const std::vector<float> out = stretchKeepingPitch(tone, kRate, 0.0, speed);
    const double seconds = static_cast<double>(out.size()) / kRate;
    const double hz = frequency(out, 0.25 * seconds, 0.75 * seconds);
    std::printf("speed %.2f: %.3f s out (expected %.3f), %.2f Hz\n", speed, seconds, 3.0 / speed,
                hz);
    EXPECT_NEAR(seconds, 3.0 / speed, 0.05 + 0.01 * 3.0 / speed) << speed;
    EXPECT_NEAR(hz, 440.0, 440.0 * 0.01) << speed;
  }
}

// A tone burst at sound time T comes out at output time (T - start) / speed: the clock that
// counts the samples played reads the sound time that is heard.
TEST(PitchKeepingStretch, OutputTimeIsSoundTimeOverSpeed) {
  std::vector<float> bursts(static_cast<std::size_t>(6.0 * kRate), 0.0f);
  const std::vector<double> at = {1.0, 2.5, 4.0, 5.2};
  for (const double t : at) {
    const auto begin = static_cast<std::size_t>(t * kRate);
    for (std::size_t i = 0; i < static_cast<std::size_t>(0.05 * kRate); ++i)
      bursts[begin + i] =
          0.8f * static_cast<float>(std::sin(2.0 * std::numbers::pi * 1000.0 * i / kRate));
  }
  for (const double speed : {0.5, 1.0, 2.0}) {
    const double start = 0.5;
    const PitchKeepingStretch clock(std::make_shared<const std::vector<float>>(bursts), kRate,
                                    start, speed);
    const std::vector<float> out = stretchKeepingPitch(bursts, kRate, start, speed);
    for (const double t : at) {
      const double expected = (t - start) / speed;
      // The first sample near the expected time louder than a third of the burst.
      const auto from = static_cast<std::size_t>(std::max(0.0, expected - 0.2) * kRate);
      std::size_t onset = from;
      while (onset < out.size() && std::abs(out[onset]) < 0.27f) ++onset;
      ASSERT_LT(onset, out.size()) << "burst at " << t << " s lost at speed " << speed;
      const double heard = clock.soundSecondsAt(static_cast<std::int64_t>(onset));
      std::printf("speed %.1f: burst at %.2f s heard at output %.4f s, clock says %.4f s\n", speed,
                  t, static_cast<double>(onset) / kRate, heard);
      EXPECT_NEAR(heard, t, 0.020) << "speed " << speed;  // the sync Done-when's 20 ms
    }
  }
}

TEST(PitchKeepingStretch, SpeedIsClampedAndTheEndStops) {
  const auto tone = std::make_shared<const std::vector<float>>(sine(220.0, 0.5));
  PitchKeepingStretch fast(tone, kRate, 0.0, 8.0);
  EXPECT_EQ(fast.speed(), kMaxPlaybackSpeed);
  PitchKeepingStretch past(tone, kRate, 10.0, 1.0);  // starts after the end
  std::vector<float> block(1024);
  std::size_t total = 0;
  for (int i = 0; i < 100; ++i) total += past.read(block);
  EXPECT_LT(total, 4096u);  // at most the stretcher's tail of silence, and it ends
  EXPECT_THROW(PitchKeepingStretch(nullptr, kRate, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
