#include "core/audio/waveform_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace chaoreo {
namespace {

std::vector<float> noise(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(n);
  for (float& x : v) x = u(rng);
  return v;
}

TEST(WaveformSummary, LevelsHalveDownToOneBucket) {
  const std::vector<float> s = noise(100000);
  const WaveformSummary w = WaveformSummary::build(s, 1000);
  EXPECT_EQ(w.level(0).size(), (100000u + 15) / 16);
  EXPECT_EQ(w.level(w.levelCount() - 1).size(), 1u);
  const MinMax all = w.level(w.levelCount() - 1)[0];
  EXPECT_EQ(all.min, *std::min_element(s.begin(), s.end()));
  EXPECT_EQ(all.max, *std::max_element(s.begin(), s.end()));
  EXPECT_DOUBLE_EQ(w.durationSeconds(), 100.0);
}

// Every column holds the samples it covers: its min/max are never inside the true range of the
// samples strictly inside it (nothing lost), and never beyond the column widened by one bucket
// of the level used (nothing invented) — at every zoom from 1 to 50,000 samples per column.
TEST(WaveformSummary, EnvelopeMatchesBruteForceAtEveryZoom) {
  const int rate = 1000;
  const std::vector<float> s = noise(200003);
  const WaveformSummary w = WaveformSummary::build(s, rate);
  for (double samplesPerColumn : {1.0, 7.0, 16.0, 100.0, 1234.5, 50000.0}) {
    SCOPED_TRACE(samplesPerColumn);
    const int columns = 37;
    const double begin = 12.3;  // seconds
    const double end = begin + samplesPerColumn * columns / rate;
    const std::vector<MinMax> env = w.envelope(begin, end, columns);
    ASSERT_EQ(env.size(), 37u);
    for (int c = 0; c < columns; ++c) {
      const double a = begin * rate + c * samplesPerColumn;
      const double b = std::min<double>(s.size(), a + samplesPerColumn);
      if (a >= s.size()) {
        EXPECT_EQ(env[c].min, 0.0f);
        continue;
      }
      // Inner samples (those wholly inside the column) must be covered.
      const auto i0 = static_cast<std::size_t>(std::ceil(a));
      const auto i1 = static_cast<std::size_t>(std::floor(b));
      for (std::size_t i = i0; i < i1; ++i) {
        ASSERT_LE(env[c].min, s[i]);
        ASSERT_GE(env[c].max, s[i]);
      }
      // Nothing from further than one coarse bucket (at most a quarter column past 16) away.
      const double slack = std::max(16.0, samplesPerColumn / 2);
      const auto lo = static_cast<std::size_t>(std::max(0.0, a - slack));
      const auto hi = static_cast<std::size_t>(std::min<double>(s.size(), b + slack));
      const auto [mn, mx] = std::minmax_element(s.begin() + lo, s.begin() + hi);
      EXPECT_GE(env[c].min, *mn);
      EXPECT_LE(env[c].max, *mx);
    }
  }
}

TEST(WaveformSummary, OutsideTheSoundIsFlat) {
  const std::vector<float> s(1000, 0.5f);
  const WaveformSummary w = WaveformSummary::build(s, 1000);
  const std::vector<MinMax> env = w.envelope(-2.0, 4.0, 6);  // seconds -2..4 of a 1 s sound
  EXPECT_EQ(env[0].max, 0.0f);
  EXPECT_EQ(env[1].max, 0.0f);
  EXPECT_EQ(env[2].max, 0.5f);
  EXPECT_EQ(env[3].max, 0.0f);
  EXPECT_TRUE(WaveformSummary::build({}, 1000).envelope(0, 1, 5).size() == 5);
}

}  // namespace
}  // namespace chaoreo
