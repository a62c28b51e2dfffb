#include "core/audio/beat_evaluation.h"

#include <gtest/gtest.h>

#include <vector>

namespace chaoreo {
namespace {

TEST(BeatEvaluation, CountsMatchesWithinTheWindowOneToOne) {
  const std::vector<double> ref = {1.0, 2.0, 3.0, 4.0};
  // 1.05 matches 1.0; 2.2 is too far; 2.95 and 3.01 both near 3.0: only one counts; 4.0 exact.
  const std::vector<double> est = {1.05, 2.2, 2.95, 3.01, 4.0};
  const BeatScore s = scoreBeats(ref, est, 0.07);
  EXPECT_EQ(s.matched, 3);
  EXPECT_DOUBLE_EQ(s.precision, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(s.recall, 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(s.fMeasure, 2 * 0.6 * 0.75 / 1.35);
  EXPECT_NEAR(s.meanAbsErrorSeconds, (0.05 + 0.01 + 0.0) / 3, 1e-12);
}

TEST(BeatEvaluation, IgnoresTheFirstSecondsWhenAsked) {
  const std::vector<double> ref = {1.0, 6.0, 7.0};
  const std::vector<double> est = {6.0, 7.0};
  EXPECT_DOUBLE_EQ(scoreBeats(ref, est, 0.07, 5.0).fMeasure, 1.0);
  EXPECT_LT(scoreBeats(ref, est, 0.07, 0.0).fMeasure, 1.0);
  EXPECT_EQ(scoreBeats({}, est).fMeasure, 0.0);
}

}  // namespace
}  // namespace chaoreo
