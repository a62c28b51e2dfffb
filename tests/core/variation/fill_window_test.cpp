// The windows of keep-length fills in the editor's two-salsa-takes session (tests/ui/
// heartbeat_test, without the GUI): train on 60_01 and 61_01, generate a variation of 60_01,
// smooth 40 of its jarring transitions with the editor's options. Each fill stays about as
// long as the fill-length rule says and never runs over the dance around it.
//
// The bug this holds down (issue 13): the seam read its velocity from the frame beyond a known
// frame even where that frame lay across another cut, so a 51-frame fill's last step was 0.24
// units (a jump between runs, 18 times the source's largest step); the root-step lengthening,
// seeing that dash, took the fill (40 frames at first) to 995 frames ([46, 1041)) over 17
// other selected transitions, and 40 selected transitions gave 16 fills.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "core/variation/smoothing_exemplars.h"
#include "core/variation/transition_smoothing.h"
#include "core/variation/variation_generation.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

TEST(FillWindowTest, FortySalsaTransitionsGetFillsOfTheRulesLengthWithinTheSourcesPace) {
  std::vector<Clip> clips;
  for (const char* name : {"60_01_scaled.bvh", "61_01_scaled.bvh"})
    clips.push_back(loadBvh(testing::corpusFile(std::string("cmu-salsa-beemsoft/") + name)));
  const Corpus corpus(std::move(clips));
  TrainingJob training;
  training.corpus = &corpus;
  training.options.threads = 2;
  const GrammarModel model = training.run().model;
  const Clip& source = corpus.clips().front();
  const ProjectVariation variation =
      generateVariation(source, 0, VariationParameters{}, "v").variation;
  const Clip played = playVariation(source, variation);

  // 40 jarring transitions spread over the variation, as the heartbeat session picks them.
  std::vector<int> jarring;
  std::vector<int> every;
  for (const ProjectTransition& t : variation.transitions) {
    every.push_back(t.index);
    if (t.jarring) jarring.push_back(t.index);
  }
  ASSERT_GE(jarring.size(), 40u);
  std::vector<int> chosen;
  for (std::size_t i = 0; i < 40; ++i) chosen.push_back(jarring[i * jarring.size() / 40]);

  // The editor's options (WorkflowController::startSmoothing).
  SmoothingOptions options;
  options.rootStepLimit = largestRootStep(source.motion);
  options.search.timeLimitMs = 0;  // the result must not depend on the machine's load
  options.search.maxExpansions = 20000;
  std::vector<const Clip*> candidates;
  for (const Clip& c : corpus.clips()) candidates.push_back(&c);
  options.exemplars = makeExemplarLibrary(model, chooseExemplarCorpus(model, candidates, source));

  const std::vector<SmoothedTransition> smoothed =
      smoothTransitions(model, played, chosen, options, {}, {}, {}, every);
  ASSERT_EQ(smoothed.size(), chosen.size());
  const double frameTime = played.motion.frameTime();
  const auto root = played.motion.translations(0);
  std::vector<ProjectFill> fills;
  for (const SmoothedTransition& s : smoothed) {
    if (!s.result) {
      // Not filled: covered by a fill whose window holds it, or a reason the user reads.
      if (s.coveredBy < 0) {
        EXPECT_FALSE(s.problem.empty()) << "frame " << s.transitionIndex << " dropped silently";
        continue;
      }
      const auto covering = std::find_if(fills.begin(), fills.end(), [&](const ProjectFill& f) {
        return f.transitionIndex == s.coveredBy;
      });
      ASSERT_NE(covering, fills.end()) << s.problem;
      EXPECT_LT(covering->begin, s.transitionIndex);
      EXPECT_GT(covering->end, s.transitionIndex);
      continue;
    }
    const ProjectFill& f = s.result->fill;
    fills.push_back(f);
    // The rule: the natural length, at least 1/3 s; lengthened for the dancer's pace at most
    // to twice that.
    const int rule = FillLength::natural().framesFor(frameTime, s.result->naturalFrames);
    EXPECT_LE(f.end - f.begin, 2 * rule)
        << "fill of frame " << f.transitionIndex << ": [" << f.begin << ", " << f.end << ")";
    // The root never steps further than the source's largest step, the seams included.
    Eigen::Vector3d previous = root[f.begin - 1];
    double largest = 0.0;
    for (const auto& translations : f.translations) {
      largest = std::max(largest, (translations[0] - previous).norm());
      previous = translations[0];
    }
    largest = std::max(largest, (root[f.end] - previous).norm());
    EXPECT_LE(largest, options.rootStepLimit)
        << "fill of frame " << f.transitionIndex << ": [" << f.begin << ", " << f.end << ")";
  }
  std::printf("40 transitions: %zu fills, %zu covered or not filled\n", fills.size(),
              smoothed.size() - fills.size());
  // Fills of about 40 frames across ~2200 frames: most transitions get a fill of their own.
  EXPECT_GE(fills.size(), 20u);
}

}  // namespace
}  // namespace chaoreo
