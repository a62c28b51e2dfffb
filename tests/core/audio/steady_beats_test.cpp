#include "core/audio/steady_beats.h"

#include <gtest/gtest.h>

namespace chaoreo {
namespace {

TEST(SteadyBeats, KeepTheOneAndSpaceTheBeatsAtTheTempo) {
  // A "1" at 1.2 s, 100 bpm (0.6 s), 4 s of sound: 0.0 0.6 1.2 1.8 2.4 3.0 3.6.
  const BeatGrid grid = steadyBeats(1.2, 100.0, 4.0, 0.3);
  ASSERT_EQ(grid.beatTimes.size(), 7u);
  EXPECT_NEAR(grid.beatTimes.front(), 0.0, 1e-9);
  EXPECT_NEAR(grid.beatTimes.back(), 3.6, 1e-9);
  EXPECT_EQ(grid.oneBeat, 2);
  EXPECT_NEAR(grid.beatTimes[2], 1.2, 1e-12);
  EXPECT_EQ(grid.offsetSeconds, 0.3);
  EXPECT_EQ(grid.countOf(3), 2);
}

TEST(SteadyBeats, NoTempoNoBeats) {
  EXPECT_TRUE(steadyBeats(1.0, 0.0, 4.0, 0.0).beatTimes.empty());
  EXPECT_TRUE(steadyBeats(1.0, 120.0, 0.0, 0.0).beatTimes.empty());
}

TEST(TappedTempo, MedianOfTheTapsSinceTheLastPause) {
  EXPECT_EQ(tappedTempo({0.0, 0.5, 1.0}), 0.0);  // three taps: not yet
  EXPECT_NEAR(tappedTempo({0.0, 0.5, 1.0, 1.5}), 120.0, 1e-9);
  // One late tap does not move the median; an old run before a pause is forgotten.
  EXPECT_NEAR(tappedTempo({0.0, 0.5, 1.0, 1.62, 2.0, 2.5}), 120.0, 1e-9);
  EXPECT_NEAR(tappedTempo({0.0, 1.0, 2.0, 3.0, 10.0, 10.4, 10.8, 11.2}), 150.0, 1e-9);
  EXPECT_EQ(tappedTempo({0.0, 1.0, 2.0, 3.0, 10.0, 10.4}), 0.0);
}

}  // namespace
}  // namespace chaoreo
