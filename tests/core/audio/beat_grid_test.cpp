#include "core/audio/beat_grid.h"

#include <gtest/gtest.h>

namespace chaoreo {
namespace {

BeatGrid everyHalfSecond(int beats, double first = 0.5) {
  BeatGrid g;
  for (int i = 0; i < beats; ++i) g.beatTimes.push_back(first + 0.5 * i);
  return g;
}

TEST(BeatGrid, CountsRunOneToEightFromTheOne) {
  BeatGrid g = everyHalfSecond(20);
  g.oneBeat = 3;
  EXPECT_EQ(g.countOf(3), 1);
  EXPECT_EQ(g.countOf(10), 8);
  EXPECT_EQ(g.countOf(11), 1);
  EXPECT_EQ(g.countOf(2), 8);  // before the one, counting backwards
  EXPECT_EQ(g.countOf(0), 6);
}

TEST(BeatGrid, BeatFramesFollowTheOffset) {
  BeatGrid g = everyHalfSecond(10);            // 0.5, 1.0, ..., 5.0
  g.offsetSeconds = 1.0;                       // sound time 1.0 plays at frame 0
  const auto frames = beatFrames(g, 0.1, 30);  // 3 s of dance at 10 fps
  // Beats at sound 1.0..3.5 are at dance 0..2.5: frames 0, 5, ..., 25; 0.5 is before frame 0.
  ASSERT_EQ(frames.size(), 6u);
  EXPECT_EQ(frames[0].frame, 0);
  EXPECT_EQ(frames[0].beat, 1);
  EXPECT_EQ(frames[5].frame, 25);
}

TEST(BeatGrid, CutFramesOnCountOneAndEveryNCounts) {
  BeatGrid g = everyHalfSecond(40, 0.0);
  g.oneBeat = 2;
  const auto ones = cutFrames(g, *CutOn::parse("count1"), 0.1, 200);
  ASSERT_FALSE(ones.empty());
  for (const auto& b : ones) EXPECT_EQ(g.countOf(b.beat), 1);
  EXPECT_EQ(ones[0].beat, 2);
  const auto fours = cutFrames(g, *CutOn::parse("counts:4"), 0.1, 200);
  for (const auto& b : fours) EXPECT_EQ((b.beat - 2) % 4, 0);
  EXPECT_EQ(fours.size(), 10u);  // beats 2, 6, ..., 38
  EXPECT_EQ(cutFrames(g, *CutOn::parse("beat"), 0.1, 200).size(), 40u);
}

TEST(BeatGrid, ParsesCutOn) {
  EXPECT_EQ(CutOn::parse("counts:3")->counts, 3);
  EXPECT_EQ(CutOn::parse("counts:3")->name(), "counts:3");
  EXPECT_FALSE(CutOn::parse("counts:0"));
  EXPECT_FALSE(CutOn::parse("counts:"));
  EXPECT_FALSE(CutOn::parse("counts:2x"));
  EXPECT_FALSE(CutOn::parse("bar"));
}

TEST(BeatGrid, NearestBeatSnapsWithinDistance) {
  BeatGrid g = everyHalfSecond(4);  // 0.5 1.0 1.5 2.0
  g.offsetSeconds = 0.25;
  EXPECT_EQ(g.nearestBeat(0.8, 0.2), 1);  // dance 0.8 = sound 1.05 -> beat at 1.0
  EXPECT_EQ(g.nearestBeat(10.0, 100.0), 3);
  EXPECT_FALSE(g.nearestBeat(0.5, 0.2));  // sound 0.75: 0.25 from both neighbours
}

TEST(BeatGrid, NearestBeatFrameIsTheBeatsOwnFrame) {
  BeatGrid g = everyHalfSecond(4);  // 0.5 1.0 1.5 2.0
  g.offsetSeconds = 0.3;            // dance times 0.2 0.7 1.2 1.7 = frames 6 21 36 51 at 30 fps
  const double frameTime = 1.0 / 30.0;
  EXPECT_EQ(g.nearestBeatFrame(20, frameTime, 0.2), 21);
  EXPECT_EQ(g.nearestBeatFrame(50, frameTime, 0.2), 51);
  EXPECT_EQ(g.nearestBeatFrame(29, frameTime, 0.3), 36);  // 0.97 s: 0.23 s from 1.2, 0.27 from 0.7
  EXPECT_FALSE(g.nearestBeatFrame(29, frameTime, 0.1));
}

}  // namespace
}  // namespace chaoreo
