// Smoothing with the exemplar fill (the default of the editor and chaoreo-cli smooth), and
// insert-mode fills at seams only a frame or two apart, on the modern-dance set.

#include <gtest/gtest.h>

#include <numeric>

#include "core/grammar/training_job.h"
#include "core/inbetween/baseline_fill.h"
#include "core/variation/smoothing_exemplars.h"
#include "core/variation/transition_smoothing.h"
#include "core/variation/variation_generation.h"
#include "tests/support/genre_corpus.h"

namespace chaoreo {
namespace {

struct Trained {
  Corpus corpus;
  GrammarModel model;
};

const Trained& modernDance() {
  static const Trained trained = [] {
    Trained t{testing::loadGenreCorpus("cmu-modern-dance-iclone"), {}};
    TrainingJob training;
    training.corpus = &t.corpus;
    training.options.threads = 2;
    t.model = training.run().model;
    return t;
  }();
  return trained;
}

std::shared_ptr<const ExemplarLibrary> libraryOf(const Trained& t) {
  std::vector<const Clip*> candidates;
  for (const Clip& c : t.corpus.clips()) candidates.push_back(&c);
  return makeExemplarLibrary(t.model,
                             chooseExemplarCorpus(t.model, candidates, t.corpus.clips().front()));
}

double angleBetween(const Posture& a, const Posture& b) {
  double sum = 0.0;
  for (std::size_t j = 0; j < a.rotations.size(); ++j)
    sum += a.rotations[j].angularDistance(b.rotations[j]);
  return sum;
}

TEST(ExemplarSmoothingTest, CorpusFindsTheTrainingClipsByPathAndFallsBackToTheSource) {
  const Trained& t = modernDance();
  std::vector<const Clip*> candidates;
  for (const Clip& c : t.corpus.clips()) candidates.push_back(&c);
  std::reverse(candidates.begin(), candidates.end());
  const ExemplarCorpus all = chooseExemplarCorpus(t.model, candidates, t.corpus.clips()[1]);
  EXPECT_FALSE(all.sourceOnly);
  EXPECT_TRUE(all.missing.empty());
  ASSERT_EQ(all.clips.size(), t.corpus.clips().size());
  for (std::size_t i = 0; i < all.clips.size(); ++i) {
    EXPECT_EQ(all.clips[i], &t.corpus.clips()[i]) << "the model's order, not the candidates'";
  }
  // Only the source at hand, under another path: it stands in, and every file is missing.
  Clip moved = t.corpus.clips()[1];
  moved.sourcePath = "/nowhere/005_11.bvh";
  const Clip* only[] = {&moved};
  const ExemplarCorpus alone = chooseExemplarCorpus(t.model, only, moved);
  EXPECT_TRUE(alone.sourceOnly);
  ASSERT_EQ(alone.clips.size(), 1u);
  EXPECT_EQ(alone.clips[0], &moved);
  EXPECT_EQ(alone.missing.size(), t.corpus.clips().size());
}

TEST(ExemplarSmoothingTest, JobFillsTheWindowWithTheExemplarFillOfTheSameGap) {
  const Trained& t = modernDance();
  const Clip& source = t.corpus.clips().front();
  VariationParameters perturbed;
  perturbed.perturbation = Eigen::Vector3d(0.5, 0.0, 0.0);
  const ProjectVariation v = generateVariation(source, 0, perturbed, "v").variation;
  const Clip played = playVariation(source, v);
  const ProjectTransition* seam = nullptr;
  for (const ProjectTransition& pt : v.transitions) {
    if (pt.index > 20 && pt.index + 20 < static_cast<int>(v.order.size())) {
      seam = &pt;
      break;
    }
  }
  ASSERT_NE(seam, nullptr);

  TransitionSmoothingJob job;
  job.model = &t.model;
  job.played = &played;
  job.transitionIndex = seam->index;
  job.options.length = FillLength::frames(12);
  EXPECT_THROW(job.run(), std::invalid_argument);  // the exemplar fill needs its corpus
  job.options.exemplars = libraryOf(t);
  const TransitionSmoothingResult result = job.run();
  const ProjectFill& fill = result.fill;
  EXPECT_EQ(fill.method, "exemplar");
  EXPECT_FALSE(result.searched);  // a chosen length needs no search
  ASSERT_TRUE(result.exemplar.has_value());
  EXPECT_GT(result.exemplar->exemplarJoints, 0);
  EXPECT_EQ(fill.bridgedSteps, 0);
  EXPECT_EQ(fill.begin, seam->index - 6);
  EXPECT_EQ(fill.end - fill.begin, 12);
  ASSERT_EQ(fill.frameCount(), 12);

  // The same frames as fillGapFromExemplars on that window, and not the SLERP line.
  Motion expected = played.motion;
  const Gap gap{.before = fill.begin - 1, .after = fill.end};
  fillGapFromExemplars(t.model, *job.options.exemplars, expected, gap, job.options.exemplarFill);
  Motion slerp = played.motion;
  fillInterpolation(slerp, gap);
  double worst = 0.0;
  double fromSlerp = 0.0;
  for (int f = fill.begin; f < fill.end; ++f) {
    const Posture made{fill.rotations[f - fill.begin], fill.translations[f - fill.begin]};
    worst = std::max(worst, angleBetween(made, expected.posture(played.skeleton, f)));
    fromSlerp += angleBetween(made, slerp.posture(played.skeleton, f));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(fromSlerp, 1e-3);
}

// Insert fills at seams a frame or two apart: each seam's floor speed is measured inside one
// run, never across the cut (and the shift) of the fill just made, so the dancer never steps
// further between two frames than in the source.
TEST(ExemplarSmoothingTest, InsertFillsAtCloseSeamsKeepTheSourcesPace) {
  const Trained& t = modernDance();
  const Clip& source = t.corpus.clips().front();
  ASSERT_GT(source.motion.frameCount(), 500);
  const double sourceLargest = largestRootStep(source.motion);
  for (const auto& [apart, length] :
       {std::pair{1, FillLength::frames(20)}, std::pair{2, FillLength::frames(20)},
        std::pair{1, FillLength::natural()}, std::pair{2, FillLength::natural()}}) {
    ProjectVariation v;
    v.parameters.placement = "travel";
    // Runs: 100 frames, `apart` frames from elsewhere, 100 frames from elsewhere again.
    for (int f = 0; f < 100; ++f) v.order.push_back(f);
    for (int f = 0; f < apart; ++f) v.order.push_back(250 + f);
    for (int f = 0; f < 100; ++f) v.order.push_back(400 + f);
    const Clip played = playVariation(source, v);
    SmoothingOptions options;
    options.mode = SmoothingMode::Insert;
    options.length = length;
    // The natural length grows until no step is over the source's largest (as the CLI sets it).
    options.rootStepLimit = sourceLargest;
    options.exemplars = libraryOf(t);
    std::vector<ProjectFill> fills;
    for (const SmoothedTransition& s :
         smoothTransitions(t.model, played, {100, 100 + apart}, options)) {
      ASSERT_TRUE(s.result.has_value()) << s.problem;
      fills.push_back(s.result->fill);
    }
    ASSERT_EQ(fills.size(), 2u);
    const Clip smoothed = spliceFills(played, fills);
    const int added = fills[0].frameCount() + fills[1].frameCount();
    EXPECT_EQ(smoothed.motion.frameCount(), played.motion.frameCount() + added);
    for (const ProjectFill& fill : fills) {
      EXPECT_EQ(fill.method, "exemplar");
      EXPECT_TRUE(fill.reachedGoal) << "every moving joint found a walk";
      // Natural: at least 1/3 s, and not the many seconds a runaway lengthening gives.
      EXPECT_LE(fill.frameCount(), 60) << length.describe() << ", " << apart << " apart";
    }
    EXPECT_LE(largestRootStep(smoothed.motion), 1.05 * sourceLargest)
        << apart << " frame(s) apart; source " << sourceLargest << ", first shift "
        << fills[0].shift.transpose() << ", second " << fills[1].shift.transpose();
  }
}

}  // namespace
}  // namespace chaoreo
