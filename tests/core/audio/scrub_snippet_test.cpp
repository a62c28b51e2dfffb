#include "core/audio/scrub_snippet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace chaoreo {
namespace {

constexpr int kRate = 1000;  // one sample a millisecond: lengths read as ms

TEST(ScrubSnippet, ShortFadedPieceAtThePlayhead) {
  std::vector<float> ramp(5000);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 1.0f + static_cast<float>(i);
  const std::vector<float> s =
      scrubSnippet(ramp, kRate, 2.0, {.seconds = 0.08, .fadeSeconds = 0.01});
  ASSERT_EQ(s.size(), 80u);
  // The middle is the sound itself, from sample 2000 on.
  EXPECT_FLOAT_EQ(s[40], ramp[2040]);
  // Faded in and out: starts and ends near silence, rises over the fade.
  EXPECT_LT(std::abs(s.front()), 0.05f * ramp[2000]);
  EXPECT_LT(std::abs(s.back()), 0.05f * ramp[2079]);
  for (std::size_t i = 1; i < 10; ++i) EXPECT_GT(s[i] / ramp[2000 + i], s[i - 1] / ramp[1999 + i]);
  EXPECT_FLOAT_EQ(s[10], ramp[2010]);
}

TEST(ScrubSnippet, NothingOutsideTheSoundAndCutAtItsEnd) {
  const std::vector<float> one(1000, 0.5f);
  EXPECT_TRUE(scrubSnippet(one, kRate, -0.1).empty());  // before the music starts
  EXPECT_TRUE(scrubSnippet(one, kRate, 1.0).empty());   // after it ends
  EXPECT_EQ(scrubSnippet(one, kRate, 0.97).size(), 30u);
  EXPECT_TRUE(scrubSnippet(one, 0, 0.5).empty());
}

TEST(ScrubThrottle, OneSnippetPerIntervalAndOnlyWhereThePlayheadMoved) {
  ScrubThrottle throttle({.minInterval = 0.05});
  EXPECT_EQ(throttle.moved(10.000, 1.0), 1.0);            // the first move plays at once
  EXPECT_FALSE(throttle.moved(10.020, 1.1).has_value());  // 20 ms later: too soon
  EXPECT_FALSE(throttle.moved(10.049, 1.2).has_value());
  EXPECT_EQ(throttle.moved(10.050, 1.3), 1.3);
  EXPECT_FALSE(throttle.moved(10.200, 1.3).has_value());  // held still: silence
  EXPECT_EQ(throttle.moved(10.260, 1.25), 1.25);          // dragged back a little
  throttle.reset();
  EXPECT_EQ(throttle.moved(10.270, 1.25), 1.25);  // a new drag starts with a snippet
}

}  // namespace
}  // namespace chaoreo
