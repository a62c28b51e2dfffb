#include "core/inbetween/exemplar_fill.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/inbetween/baseline_fill.h"
#include "core/inbetween/inbetween_evaluation.h"
#include "core/inbetween/resample_clip.h"
#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

double angularDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

std::vector<Clip> salsaAt30(std::initializer_list<const char*> names) {
  std::vector<Clip> clips;
  for (const char* name : names) {
    const Clip clip = loadBvh(testing::corpusFile(std::string("cmu-salsa-beemsoft/") + name));
    clips.push_back(resampleClip(clip, 30.0, 1.0 / 60.0));  // the files say 120 fps; it is 60
  }
  return clips;
}

struct SalsaGrammar {
  std::vector<Clip> training = salsaAt30({"60_01_scaled.bvh", "61_01_scaled.bvh"});
  GrammarModel model = [this] {
    const Corpus corpus(training);
    return TrainingJob{&corpus, {}, {}}.run().model;
  }();
  ExemplarLibrary library{model, training};
};

const SalsaGrammar& salsa() {
  static const SalsaGrammar grammar;
  return grammar;
}

// A gap cut out of a training clip: the corpus holds the very frames that were removed, so
// with the walk's full detail, no time warp and no seams the fill must give them back.
TEST(ExemplarFill, RebuildsAGapCutFromTheCorpusItself) {
  const SalsaGrammar& g = salsa();
  ExemplarFillOptions options;
  options.warps = {1.0};
  options.detailGain = options.rootGain = options.rootTravelGain = 1.0;
  options.seams.halfLifeSeconds = 0.0;
  options.plantTolerance = 0.0;
  options.footLock.enabled = false;
  const Motion& truth = g.training[0].motion;
  Motion motion = truth;
  const Gap gap{.before = 400, .after = 431};
  const ExemplarFillResult made = fillGapFromExemplars(g.model, g.library, motion, gap, options);
  EXPECT_EQ(made.unmatchedJoints, 0);
  EXPECT_GT(made.exemplarJoints, 0);
  for (int j = 0; j < motion.jointCount(); ++j) {
    for (int f = gap.before + 1; f < gap.after; ++f) {
      EXPECT_LT(angularDistance(motion.rotation(j, f), truth.rotation(j, f)), 1e-6)
          << j << " " << f;
    }
  }
  EXPECT_LT((motion.translations(0)[415] - truth.translations(0)[415]).norm(), 1e-6);
}

TEST(ExemplarFill, MeetsBothKnownFramesAndRejectsABadGap) {
  const SalsaGrammar& g = salsa();
  Motion motion = g.training[1].motion;
  const Motion original = motion;
  const Gap gap{.before = 100, .after = 146};
  fillGapFromExemplars(g.model, g.library, motion, gap);
  for (int j = 0; j < motion.jointCount(); ++j) {
    EXPECT_TRUE(motion.rotation(j, gap.before).isApprox(original.rotation(j, gap.before)));
    EXPECT_TRUE(motion.rotation(j, gap.after).isApprox(original.rotation(j, gap.after)));
    // No jump into the gap: the first fill frame is as close to the frame before as the
    // corpus's own frame step allows (a few degrees at 30 fps).
    EXPECT_LT(angularDistance(motion.rotation(j, gap.before + 1), motion.rotation(j, gap.before)),
              0.35)
        << j;
  }
  EXPECT_THROW(fillGapFromExemplars(g.model, g.library, motion, {.before = 10, .after = 100000}),
               std::invalid_argument);
}

// The bar on the shared salsa split (train one couple, test the other, LaFAN1
// protocol): the default fill is closer to the truth than SLERP on L2P at 30 frames, by a
// margin larger than the difference between the two dancers' halves of the table.
// rootYawGain splits the root's residual about the vertical: at 0 the fill's root turns as the
// SLERP line does (no twist about y left in fill * line^-1) while its tilt still follows the
// walk; without the split the same walk also turns the root.
TEST(ExemplarFill, RootYawGainZeroKeepsTheLinesHeadingButNotItsTilt) {
  const SalsaGrammar& g = salsa();
  const Gap gap{.before = 200, .after = 246};
  double turned = 0.0;  // largest y part of fill * line^-1 without the split
  for (const double yaw : {-1.0, 0.0}) {
    ExemplarFillOptions options;
    options.rootGain = 1.0;
    options.rootYawGain = yaw;
    options.seams.halfLifeSeconds = 0.0;  // seams add their own offset to the root
    options.plantTolerance = 0.0;
    options.footLock.enabled = false;
    Motion motion = g.training[1].motion;
    fillGapFromExemplars(g.model, g.library, motion, gap, options);
    const auto r = motion.rotations(0);
    double twist = 0.0;
    double swing = 0.0;
    for (int f = gap.before + 1; f < gap.after; ++f) {
      const Eigen::Quaterniond line = r[gap.before].slerp(gap.weight(f), r[gap.after]);
      Eigen::Quaterniond delta = r[f] * line.conjugate();
      if (delta.w() < 0.0) delta.coeffs() *= -1.0;
      twist = std::max(twist, std::abs(delta.y()));
      swing = std::max(swing, std::hypot(delta.x(), delta.z()));
    }
    if (yaw < 0.0) {
      turned = twist;
    } else {
      EXPECT_LT(twist, 1e-9);
      EXPECT_GT(swing, 1e-3) << "the root's tilt no longer follows the walk";
    }
  }
  EXPECT_GT(turned, 1e-3) << "this gap's walk does not turn the root: pick another";
}

TEST(ExemplarFillCorpus, DefaultFillBeatsSlerpOnSalsaAtThirtyFrames) {
  const SalsaGrammar& g = salsa();
  const std::vector<Clip> test = salsaAt30({"60_10_scaled.bvh", "61_10_scaled.bvh"});
  InbetweenEvaluation evaluation{.training = &g.training, .test = &test};
  evaluation.settings.lengths = {30};
  evaluation.methods = {
      {"interpolation",
       [](Motion& m, const Gap& gap) {
         fillInterpolation(m, gap);
         return true;
       }},
      {"chaoreo", [&](Motion& m, const Gap& gap) {
         return fillGapFromExemplars(g.model, g.library, m, gap).unmatchedJoints == 0;
       }}};
  const auto rows = evaluation.run();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].complete, rows[1].windows);
  EXPECT_LT(rows[1].scores.l2p, 0.95 * rows[0].scores.l2p)
      << "chaoreo " << rows[1].scores.l2p << " vs SLERP " << rows[0].scores.l2p;
  EXPECT_LT(rows[1].scores.npss, rows[0].scores.npss);
}

}  // namespace
}  // namespace chaoreo
