// A smoothed variation of each shared genre, as the editor and chaoreo-cli smooth make it with
// their defaults (travel placement, keep-length fills of the natural length, at least 1/3 s):
// the dancer never moves faster on the floor than in the source clip (issue 13, "a variation
// that travels like a dancer").

#include <gtest/gtest.h>

#include "core/grammar/training_job.h"
#include "core/variation/smoothing_exemplars.h"
#include "core/variation/transition_smoothing.h"
#include "core/variation/variation_generation.h"
#include "tests/support/genre_corpus.h"

namespace chaoreo {
namespace {

struct Genre {
  const char* folder;
  const char* clip;
};

class SmoothedVariationTest : public ::testing::TestWithParam<Genre> {};

TEST_P(SmoothedVariationTest, NoRootStepExceedsTheSourcesLargestAndNoCutTeleports) {
  const Corpus corpus = testing::loadGenreCorpus(GetParam().folder);
  TrainingJob training;
  training.corpus = &corpus;
  training.options.threads = 2;
  const GrammarModel model = training.run().model;
  const Clip* source = nullptr;
  for (const Clip& c : corpus.clips()) {
    if (c.name.find(GetParam().clip) != std::string::npos) source = &c;
  }
  ASSERT_NE(source, nullptr) << GetParam().clip;

  // chaoreo-cli vary's defaults (perturbation 0.05), travel placement.
  const VariationParameters parameters = toVariationParameters(VariationSettings{});
  ASSERT_EQ(parameters.placement, "travel");
  const ProjectVariation variation = generateVariation(*source, 0, parameters, "v").variation;
  const Clip played = playVariation(*source, variation);
  const double sourceLargest = largestRootStep(source->motion);

  // Every cut: the root moves no more than the source's own step after the frame before it.
  const auto sourceRoot = source->motion.translations(0);
  const auto playedRoot = played.motion.translations(0);
  // The source's own step after frame p (none for a hold, the last step at the clip's end).
  const auto ownStep = [&](const ProjectTransition& t) -> Eigen::Vector3d {
    const int p = t.from;
    if (t.to == p) return Eigen::Vector3d::Zero();
    if (p + 1 < source->motion.frameCount()) return sourceRoot[p + 1] - sourceRoot[p];
    return sourceRoot[p] - sourceRoot[p - 1];
  };
  std::vector<int> every;
  for (const ProjectTransition& t : variation.transitions) {
    every.push_back(t.index);
    const Eigen::Vector3d own = ownStep(t);
    const Eigen::Vector3d step = playedRoot[t.index] - playedRoot[t.index - 1];
    // On the floor exactly the source's own step; height is kept as captured, so a cut between
    // a low and a high posture may step up or down (smoothed below).
    EXPECT_NEAR(std::hypot(step.x(), step.z()), std::hypot(own.x(), own.z()), 1e-6)
        << "cut at " << t.index;
    // (A mild cut can still step up or down a little more than the source ever does in one
    // frame: up to 0.018 units against 0.0137 on salsa 60_01; smoothing every transition,
    // below, takes that out too.)
  }
  ASSERT_GT(every.size(), 3u);

  SmoothingOptions options;  // as chaoreo-cli smooth and the editor set them
  options.rootStepLimit = largestRootStep(source->motion);
  options.search.timeLimitMs = 0;  // the result must not depend on the machine's load
  options.search.maxExpansions = 20000;
  // The exemplar fill (the default) reads the clips the grammar was trained on.
  std::vector<const Clip*> candidates;
  for (const Clip& c : corpus.clips()) candidates.push_back(&c);
  const ExemplarCorpus exemplarCorpus = chooseExemplarCorpus(model, candidates, *source);
  ASSERT_FALSE(exemplarCorpus.sourceOnly);
  ASSERT_EQ(exemplarCorpus.clips.size(), corpus.clips().size());
  options.exemplars = makeExemplarLibrary(model, exemplarCorpus);
  std::vector<ProjectFill> fills;
  int covered = 0;
  for (const SmoothedTransition& s : smoothTransitions(model, played, every, options)) {
    if (s.result) {
      EXPECT_EQ(s.result->fill.method, "exemplar");
      fills.push_back(s.result->fill);
    } else {
      EXPECT_NE(s.problem.find("inside the fill"), std::string::npos) << s.problem;
      ++covered;
    }
  }
  ASSERT_FALSE(fills.empty());
  const Clip smoothed = spliceFills(played, fills);
  EXPECT_EQ(smoothed.motion.frameCount(), played.motion.frameCount());  // keep-length
  const double smoothedLargest = largestRootStep(smoothed.motion);
  RecordProperty("source_largest_step", std::to_string(sourceLargest));
  RecordProperty("smoothed_largest_step", std::to_string(smoothedLargest));
  std::printf(
      "%s: %zu transitions, %zu fills, %d covered by a fill; largest root step: source %.4f, "
      "variation %.4f, smoothed %.4f\n",
      GetParam().clip, every.size(), fills.size(), covered, sourceLargest,
      largestRootStep(played.motion), smoothedLargest);
  EXPECT_LE(smoothedLargest, sourceLargest);
}

INSTANTIATE_TEST_SUITE_P(SharedGenres, SmoothedVariationTest,
                         ::testing::Values(Genre{"cmu-salsa-beemsoft", "60_01"},
                                           Genre{"cmu-modern-dance-iclone", "005_02"}),
                         [](const auto& genre) {
                           return std::string(genre.param.folder).find("salsa") != std::string::npos
                                      ? std::string("Salsa")
                                      : std::string("ModernDance");
                         });

}  // namespace
}  // namespace chaoreo
