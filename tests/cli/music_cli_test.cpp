// chaoreo-cli beats, info on a sound file, and vary --audio --cut-on, run as a user would on
// click tracks synthesised here (tests/support/synthetic_music.h).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/variation/variation_record.h"
#include "tests/support/corpus.h"
#include "tests/support/run_command.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"

namespace chaoreo {
namespace {

using ::testing::HasSubstr;
using testing::runCommand;
using testing::shellQuote;

std::string cli() {
  return shellQuote(CHAOREO_CLI);
}

class MusicCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchFolder("cli");
    const test::SynthTrack track =
        test::synthesizeTrack({.name = "click", .bpm = 120.0, .seconds = 14.0, .firstBeat = 0.3});
    truth_ = track.beatTimes;
    wav_ = test::writeSoundFile(dir_ / "click 120.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 1,
                                track.samples);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  nlohmann::json beatsJson() {
    const auto r = runCommand(cli() + " beats " + shellQuote(wav_.string()) + " --json");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  std::filesystem::path dir_, wav_;
  std::vector<double> truth_;
};

TEST_F(MusicCli, BeatsPrintsTempoAndBeatTimes) {
  const nlohmann::json j = beatsJson();
  EXPECT_NEAR(j["duration"].get<double>(), 14.0, 1e-3);
  EXPECT_NEAR(j["tempo_bpm"].get<double>(), 120.0, 2.4);
  EXPECT_GE(j["confidence"].get<double>(), 0.0);
  const auto beats = j["beats"].get<std::vector<double>>();
  EXPECT_EQ(j["beat_count"].get<std::size_t>(), beats.size());
  // After aubio's first seconds every beat is within 70 ms of a true one.
  int matched = 0;
  for (double t : beats) {
    if (t < 5.0) continue;
    for (double r : truth_) matched += std::abs(t - r) <= 0.07 ? 1 : 0;
  }
  EXPECT_GE(matched, 17);  // 18 true beats in 5..14 s
  const auto human = runCommand(cli() + " beats " + shellQuote(wav_.string()));
  EXPECT_EQ(human.exitCode, 0);
  EXPECT_THAT(human.out, HasSubstr("bpm"));
}

TEST_F(MusicCli, InfoDescribesASoundFile) {
  const auto r = runCommand(cli() + " info " + shellQuote(wav_.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto f = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(f["kind"], "audio");
  EXPECT_EQ(f["sample_rate"], 44100);
  EXPECT_EQ(f["channels"], 1);
  EXPECT_NEAR(f["duration"].get<double>(), 14.0, 1e-3);
}

TEST_F(MusicCli, NotAudioIsAClearError) {
  std::ofstream(dir_ / "song.mp3") << "not a song\n";
  const auto r = runCommand(cli() + " beats " + shellQuote((dir_ / "song.mp3").string()));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, HasSubstr("song.mp3"));
  EXPECT_THAT(r.err, HasSubstr("not an audio file"));
  const auto missing = runCommand(cli() + " beats " + shellQuote((dir_ / "gone.wav").string()));
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_THAT(missing.err, HasSubstr("gone.wav: audio file not found"));
}

// The Done-when: with --cut-on beat every abrupt transition falls on a beat frame. The beat
// frames are computed here from `beats --json`, the offset and the BVH's frame time, not taken
// from vary's own output.
TEST_F(MusicCli, VaryCutsOnlyOnBeatFrames) {
  const auto source = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto beats = beatsJson()["beats"].get<std::vector<double>>();
  struct Case {
    std::string cutOn;
    double offset;
    int every;
  };
  for (const Case& c : {Case{"beat", 0.0, 1}, Case{"count1", 0.25, 8}, Case{"counts:2", 1.0, 2}}) {
    SCOPED_TRACE(c.cutOn);
    const auto out = dir_ / ("vary-" + std::to_string(c.every) + ".bvh");
    const auto r = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                              shellQuote(out.string()) + " --perturb 0.5,0,0 --audio " +
                              shellQuote(wav_.string()) + " --cut-on " + c.cutOn + " --offset " +
                              std::to_string(c.offset) + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double frameTime = j["source"]["frame_time"].get<double>();
    const int length = j["length"].get<int>();
    std::vector<int> beatFrames;  // the dance's beat frames, in order
    for (double t : beats) {
      const double f = std::round((t - c.offset) / frameTime);
      if (f >= 0 && f < length && (beatFrames.empty() || beatFrames.back() != f))
        beatFrames.push_back(static_cast<int>(f));
    }
    std::set<int> allowed;
    for (std::size_t i = 0; i < beatFrames.size(); i += static_cast<std::size_t>(c.every))
      allowed.insert(beatFrames[i]);
    const auto order = j["order"].get<std::vector<int>>();
    int transitions = 0;
    for (std::size_t k = 1; k < order.size(); ++k) {
      if (order[k] == order[k - 1] + 1) continue;
      ++transitions;
      EXPECT_TRUE(allowed.count(static_cast<int>(k))) << "transition at frame " << k;
    }
    EXPECT_GT(transitions, 0);
    EXPECT_EQ(static_cast<std::size_t>(transitions), j["transitions"].size());
    EXPECT_EQ(j["music"]["cut_on"], c.cutOn);
    // The sidecar keeps the music, and smooth-compatible order.
    const VariationRecord record = loadVariationRecord(variationSidecarPath(out));
    EXPECT_EQ(record.order, order);
    EXPECT_EQ(record.music["cut_on"], c.cutOn);
  }
}

TEST_F(MusicCli, VaryMinimumRunInCounts) {
  const auto source = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto out = dir_ / "vary-min.bvh";
  const auto r = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                            shellQuote(out.string()) + " --perturb 1,0,0 --audio " +
                            shellQuote(wav_.string()) + " --min-run-counts 4 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double frameTime = j["source"]["frame_time"].get<double>();
  int previous = 0;
  for (const auto& t : j["transitions"]) {
    const int index = t["index"].get<int>();
    // Four beats at 120 bpm are 2 s; allow a frame of rounding.
    EXPECT_GE((index - previous) * frameTime, 2.0 - 2 * frameTime) << index;
    previous = index;
  }
}

TEST_F(MusicCli, VaryRefusesABadCutOn) {
  const auto source = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto r = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                            shellQuote((dir_ / "x.bvh").string()) + " --audio " +
                            shellQuote(wav_.string()) + " --cut-on bars");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, HasSubstr("--cut-on 'bars'"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.bvh"));
}

}  // namespace
}  // namespace chaoreo
