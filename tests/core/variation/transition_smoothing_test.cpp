#include "core/variation/transition_smoothing.h"

#include <gtest/gtest.h>

#include <atomic>
#include <optional>

#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "core/variation/variation_generation.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

TEST(TransitionSmoothingTest, FillReplacesTheWindowAndEndsMatchTheNeighbours) {
  // The whole modern-dance set: a grammar of a few hundred frames leaves states unreachable.
  std::vector<Clip> clips;
  for (const char* name : {"005_02", "005_11", "005_16", "005_17"}) {
    clips.push_back(
        loadBvh(testing::corpusFile(std::string("cmu-modern-dance-iclone/") + name + ".bvh")));
  }
  const Corpus corpus(std::move(clips));
  TrainingJob training;
  training.corpus = &corpus;
  training.options.threads = 2;
  const GrammarModel model = training.run().model;

  const Clip& source = corpus.clips().front();
  VariationParameters perturbed;
  perturbed.perturbation = Eigen::Vector3d(0.5, 0.0, 0.0);
  const ProjectVariation v = generateVariation(source, 0, perturbed, "v").variation;
  const Clip played = playVariation(source, v);
  TransitionSmoothingJob job;
  job.model = &model;
  job.played = &played;
  job.options.search.timeLimitMs = 300;  // keeps the test quick; a failure still returns a fill
  job.options.length = FillLength::frames(12);
  job.options.method = FillMethod::StatePath;  // the exemplar fill: below
  // The first seam away from both ends that the grammar can bridge.
  std::optional<TransitionSmoothingResult> found;
  ProjectTransition seam;
  int tried = 0;
  for (const ProjectTransition& t : v.transitions) {
    if (t.index <= 10 || t.index + 10 >= static_cast<int>(v.order.size())) continue;
    job.transitionIndex = t.index;
    TransitionSmoothingResult r = job.run();
    ++tried;
    if (r.search.reachedGoal) {
      found = std::move(r);
      seam = t;
      break;
    }
    EXPECT_FALSE(r.search.reason.empty());               // a failure always says why
    EXPECT_EQ(r.fill.frameCount(), 12);                  // and still gives the best partial fill
  }
  ASSERT_TRUE(found.has_value()) << "none of " << tried << " seams was bridged";
  const TransitionSmoothingResult& result = *found;
  const ProjectFill& fill = result.fill;
  EXPECT_EQ(fill.transitionIndex, seam.index);
  EXPECT_EQ(fill.end - fill.begin, fill.frameCount());  // same length: frames do not shift
  EXPECT_LE(fill.begin, seam.index - 1);
  EXPECT_GE(fill.end, seam.index + 1);
  EXPECT_GT(fill.expansions, 0);
  EXPECT_EQ(fill.end - fill.begin, 12);
  EXPECT_EQ(fill.begin, seam.index - 6);  // half before the seam, half after
  EXPECT_EQ(fill.method, "search");
  EXPECT_EQ(fill.observedSteps + fill.bridgedSteps, 13);  // exactly the fill's frames + 1 steps
  // The fill changes the seam's frame: summed over joints, its rotations move.
  double moved = 0;
  const auto& seamFrame = fill.rotations[static_cast<std::size_t>(seam.index - fill.begin)];
  for (int j = 0; j < model.jointCount(); ++j) {
    moved += seamFrame[j].angularDistance(played.motion.rotation(j, seam.index));
  }
  EXPECT_GT(moved, 0.05);

  job.transitionIndex = seam.index;
  std::atomic<bool> cancel{true};
  job.progress.cancelRequested = &cancel;
  EXPECT_THROW(job.run(), Cancelled);
  job.progress.cancelRequested = nullptr;
  job.transitionIndex = 0;
  EXPECT_THROW(job.run(), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
