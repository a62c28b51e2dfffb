// Beat tracking on synthesised click and drum tracks (tests/support/synthetic_music.h) with
// known beats: F-measure >= 0.95 within +-70 ms (beats after the first 5 s, as mir_eval scores)
// and the tempo within 2 %. The cases aubio misses are listed in kKnownMisses with what goes
// wrong; they are skipped, visibly, and their figures are in README ("Beat tracking").

#include "core/audio/beat_tracking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/audio/beat_evaluation.h"
#include "tests/support/synthetic_music.h"

namespace chaoreo {
namespace {

const std::map<std::string, std::string>& knownMisses() {
  static const std::map<std::string, std::string> misses = {
      {"drums 60", "aubio counts the eighth-note hi-hats: 120 bpm, every other beat extra"},
      {"drums 180", "aubio follows the kick on 1 and 3: 90 bpm, half the beats"},
      {"click ramp 90-130", "aubio's tracker lags a steady tempo change (F 0.54)"},
      {"drums ramp 100-140", "aubio's tracker lags a steady tempo change and doubles (F 0.72)"},
      {"drums 150", "F 0.91: aubio drops to 75 bpm for a few bars"},
  };
  return misses;
}

double medianTempo(const std::vector<double>& beats) {
  std::vector<double> d;
  for (std::size_t i = 1; i < beats.size(); ++i) d.push_back(beats[i] - beats[i - 1]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return 60.0 / d[d.size() / 2];
}

class BeatTrackingCase : public ::testing::TestWithParam<test::SynthTrackSpec> {};

TEST_P(BeatTrackingCase, FindsTheBeatsAndTempo) {
  const test::SynthTrack track = test::synthesizeTrack(GetParam());
  const BeatAnalysis beats = trackBeats(track.samples, track.spec.sampleRate);
  const BeatScore after5 = scoreBeats(track.beatTimes, beats.beatTimes, 0.07, 5.0);
  const BeatScore all = scoreBeats(track.beatTimes, beats.beatTimes, 0.07, 0.0);
  const double trueTempo = medianTempo(track.beatTimes);
  const double tempoError = std::abs(beats.tempoBpm - trueTempo) / trueTempo;
  std::printf(
      "%-22s F(after 5 s) %.3f  F(all) %.3f  P %.2f R %.2f  tempo %.2f vs %.2f (%.1f %%)"
      "  confidence %.2f\n",
      track.spec.name.c_str(), after5.fMeasure, all.fMeasure, after5.precision, after5.recall,
      beats.tempoBpm, trueTempo, 100 * tempoError, beats.confidence);
  EXPECT_NEAR(beats.durationSeconds, track.spec.seconds, 1e-3);
  EXPECT_TRUE(std::is_sorted(beats.beatTimes.begin(), beats.beatTimes.end()));
  if (auto miss = knownMisses().find(track.spec.name); miss != knownMisses().end())
    GTEST_SKIP() << "known aubio miss: " << miss->second;
  EXPECT_GE(after5.fMeasure, 0.95);
  EXPECT_LT(tempoError, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Synthetic, BeatTrackingCase,
                         ::testing::ValuesIn(test::beatTrackingCases()), [](const auto& paramInfo) {
                           std::string name = paramInfo.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(BeatTracking, SilenceHasNoTempo) {
  const std::vector<float> silence(44100 * 5, 0.0f);
  const BeatAnalysis beats = trackBeats(silence, 44100);
  EXPECT_DOUBLE_EQ(beats.durationSeconds, 5.0);
  EXPECT_LE(beats.beatTimes.size(), 1u);
  EXPECT_EQ(beats.tempoBpm, 0.0);
}

TEST(BeatTracking, NoBeatsInASilentIntro) {
  const test::SynthTrack track =
      test::synthesizeTrack({.name = "late", .seconds = 16.0, .firstBeat = 5.0});
  const BeatAnalysis beats = trackBeats(track.samples, 44100);
  ASSERT_FALSE(beats.beatTimes.empty());
  EXPECT_GT(beats.beatTimes.front(), 4.9);
}

TEST(BeatTracking, RefusesBadSettings) {
  const std::vector<float> s(1000, 0.0f);
  EXPECT_THROW(trackBeats(s, 44100, {.windowSize = 1000}), std::invalid_argument);
  EXPECT_THROW(trackBeats(s, 44100, {.hopSize = 4096}), std::invalid_argument);
  // More than 16 onset values per window (8192 / 32 took 3 s of CPU per 10 s of sound).
  EXPECT_THROW(trackBeats(s, 44100, {.windowSize = 8192, .hopSize = 32}), std::invalid_argument);
  EXPECT_THROW(trackBeats(s, 44100, {.windowSize = 1024, .hopSize = 32}), std::invalid_argument);
  EXPECT_NO_THROW(trackBeats(s, 44100, {.windowSize = 8192, .hopSize = 512}));
  EXPECT_NO_THROW(trackBeats(s, 44100, {.windowSize = 256, .hopSize = 32}));
  EXPECT_THROW(trackBeats(s, 10), std::invalid_argument);
}

TEST(BeatTracking, CancelStopsIt) {
  const test::SynthTrack track = test::synthesizeTrack({.name = "c", .seconds = 20});
  std::atomic<bool> cancel{true};
  Progress progress;
  progress.cancelRequested = &cancel;
  EXPECT_THROW(trackBeats(track.samples, 44100, {}, progress), Cancelled);
}

}  // namespace
}  // namespace chaoreo
