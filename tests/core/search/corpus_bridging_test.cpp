// Bridging over random pairs of training postures of both shared genres, with the default
// search settings (a smaller sample than bench_search's 200 pairs, so that it stays fast):
// the kinematic bridges and the influence relaxation (docs/search.md) must let the search reach
// the goal, and the node bound must hold on every search.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "core/search/body_state_search.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

struct BridgingTally {
  int pairs = 0;
  int bridged = 0;
  int peakNodes = 0;
  std::vector<std::string> failures;
};

BridgingTally bridgeRandomPairs(const std::vector<std::string>& files, int pairs, int gapFrames) {
  std::vector<Clip> clips;
  for (const std::string& f : files) clips.push_back(loadBvh(testing::corpusFile(f)));
  const Corpus corpus(std::move(clips));
  const GrammarModel model = TrainingJob{&corpus, {}, {}}.run().model;
  const Skeleton& skeleton = model.skeleton();
  std::mt19937 random(7);
  const int last = static_cast<int>(corpus.clips().size()) - 1;
  BridgingTally tally;
  for (int i = 0; i < pairs; ++i) {
    const Clip& from = corpus.clips()[std::uniform_int_distribution<int>(0, last)(random)];
    const Clip& to = corpus.clips()[std::uniform_int_distribution<int>(0, last)(random)];
    const int a = std::uniform_int_distribution<int>(0, from.motion.frameCount() - 1)(random);
    const int b = std::uniform_int_distribution<int>(0, to.motion.frameCount() - 1)(random);
    BodyStateSearch search{.model = &model,
                           .start = model.snapPosture(from.motion.posture(skeleton, a)),
                           .goal = model.snapPosture(to.motion.posture(skeleton, b))};
    search.settings.exactSteps = gapFrames + 1;
    search.settings.timeLimitMs = 0.0;  // the expansion budget alone: same result under load
    const SearchResult r = search.run();
    ++tally.pairs;
    tally.peakNodes = std::max(tally.peakNodes, r.peakNodes);
    EXPECT_LE(r.peakNodes, search.settings.maxNodes);
    if (r.reachedGoal) {
      ++tally.bridged;
    } else {
      EXPECT_FALSE(r.reason.empty());
      tally.failures.push_back(from.name + ":" + std::to_string(a) + " -> " + to.name + ":" +
                               std::to_string(b) + ": " + r.reason);
    }
  }
  return tally;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(CorpusBridging, SalsaRandomTrainingPairsAreBridged) {
  const BridgingTally t = bridgeRandomPairs(
      {"cmu-salsa-beemsoft/60_01_scaled.bvh", "cmu-salsa-beemsoft/61_01_scaled.bvh"}, 25, 60);
  EXPECT_EQ(t.bridged, t.pairs) << joined(t.failures);
}

TEST(CorpusBridging, ModernDanceRandomTrainingPairsAreBridged) {
  const BridgingTally t = bridgeRandomPairs(
      {"cmu-modern-dance-iclone/005_02.bvh", "cmu-modern-dance-iclone/005_11.bvh",
       "cmu-modern-dance-iclone/005_16.bvh", "cmu-modern-dance-iclone/005_17.bvh"},
      25, 60);
  EXPECT_EQ(t.bridged, t.pairs) << joined(t.failures);
}

}  // namespace
}  // namespace chaoreo
