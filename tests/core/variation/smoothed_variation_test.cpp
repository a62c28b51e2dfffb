// A smoothed variation of each shared genre, as the editor and chaoreo-cli smooth make it with
// their defaults (travel placement, keep-length fills of the natural length, at least 1/3 s):
// the dancer never moves faster on the floor than in the source clip (issue 13, "a variation
// that travels like a dancer"), and no limb moves faster inside a fill than it ever does in the
// source (the kick issue 13 saw: a leg thrown out and back within a few frames).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/grammar/training_job.h"
#include "core/motion/forward_kinematics.h"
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

// How fast and how suddenly limbs move in frames [begin, end) of `clip`: the largest step
// from frame f - 1 to f and the largest change of step (second difference) at f, of any joint
// or end site relative to the root's position, whatever the dancer's travel over the floor.
struct LimbMotion {
  double step = 0.0;
  double jolt = 0.0;
};
LimbMotion largestLimbMotion(const Clip& clip, int begin, int end) {
  LimbMotion largest;
  std::vector<Eigen::Vector3d> previous;
  std::vector<Eigen::Vector3d> previousStep;
  for (int f = std::max(begin - 1, 0); f < std::min(end, clip.motion.frameCount()); ++f) {
    const WorldPose pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, f));
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& p : pose.jointPositions)
      points.push_back(p - pose.jointPositions[0]);
    for (const Eigen::Vector3d& p : pose.endSitePositions)
      points.push_back(p - pose.jointPositions[0]);
    std::vector<Eigen::Vector3d> steps;
    for (std::size_t i = 0; i < previous.size(); ++i) {
      steps.push_back(points[i] - previous[i]);
      largest.step = std::max(largest.step, steps.back().norm());
      if (!previousStep.empty())
        largest.jolt = std::max(largest.jolt, (steps.back() - previousStep[i]).norm());
    }
    previous = std::move(points);
    previousStep = std::move(steps);
  }
  return largest;
}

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

  // No kick: inside every fill, seams included, no limb changes its step between two frames
  // more than the source's limbs ever do (a limb flicked out and back in a frame, as a fill's
  // residual that jumped where it passed half a turn did on modern dance: 11.9 units against
  // the source's 11.4; 3.7 since).
  const LimbMotion sourceLimbs = largestLimbMotion(*source, 1, source->motion.frameCount());
  LimbMotion fillLimbs;
  int worstFill = -1;
  for (const ProjectFill& fill : fills) {
    const LimbMotion limbs = largestLimbMotion(smoothed, fill.begin, fill.end + 2);
    if (limbs.jolt > fillLimbs.jolt) worstFill = fill.transitionIndex;
    fillLimbs.jolt = std::max(fillLimbs.jolt, limbs.jolt);
    fillLimbs.step = std::max(fillLimbs.step, limbs.step);
  }
  const LimbMotion unsmoothed = largestLimbMotion(played, 1, played.motion.frameCount());
  std::printf(
      "%s: largest limb step / change of step (relative to the root): source %.4f / %.4f, "
      "fills %.4f / %.4f (worst change at %d), unsmoothed variation %.4f / %.4f\n",
      GetParam().clip, sourceLimbs.step, sourceLimbs.jolt, fillLimbs.step, fillLimbs.jolt,
      worstFill, unsmoothed.step, unsmoothed.jolt);
  EXPECT_LE(fillLimbs.jolt, sourceLimbs.jolt) << "the fill of transition " << worstFill;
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
