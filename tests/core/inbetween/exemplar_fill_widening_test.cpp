// A joint whose state's grammar neighbourhood holds no corpus frame far enough from the end of
// its take for the gap's walk takes its walk from any corpus frame (ExemplarFillResult::
// widenedJoints) instead of SLERP: on modern dance, 60-frame gaps between random training
// postures (bench_search's pairs) left 10 of 200 fills with such a joint before.

#include <gtest/gtest.h>

#include <random>

#include "core/grammar/training_job.h"
#include "core/inbetween/exemplar_fill.h"
#include "tests/support/genre_corpus.h"

namespace chaoreo {
namespace {

TEST(ExemplarFillWidening, EveryMovingJointGetsAWalkInLongGapsOnModernDance) {
  const Corpus corpus = testing::loadGenreCorpus("cmu-modern-dance-iclone");
  TrainingJob training;
  training.corpus = &corpus;
  training.options.threads = 2;
  const GrammarModel model = training.run().model;
  const ExemplarLibrary library(model, corpus.clips());
  const Skeleton& skeleton = model.skeleton();
  const auto& clips = corpus.clips();
  constexpr int kGap = 60;
  std::mt19937 random(2024);  // bench_search's pairs, in its order
  std::uniform_int_distribution<int> pickClip(0, static_cast<int>(clips.size()) - 1);
  int fills = 0;
  int widened = 0;
  for (int i = 0; i < 200 && widened < 3; ++i) {
    const int a = pickClip(random);
    const int b = pickClip(random);
    const int from =
        std::uniform_int_distribution<int>(1, clips[a].motion.frameCount() - 1)(random);
    const int to = std::uniform_int_distribution<int>(0, clips[b].motion.frameCount() - 1)(random);
    Motion motion(skeleton, kGap + 3, clips[a].motion.frameTime());
    motion.setPosture(0, clips[a].motion.posture(skeleton, from - 1));
    motion.setPosture(1, clips[a].motion.posture(skeleton, from));
    motion.setPosture(kGap + 2, clips[b].motion.posture(skeleton, to));
    const ExemplarFillResult made =
        fillGapFromExemplars(model, library, motion, {.before = 1, .after = kGap + 2});
    ++fills;
    EXPECT_EQ(made.unmatchedJoints, 0) << "pair " << i;
    widened += made.widenedJoints > 0 ? 1 : 0;
  }
  RecordProperty("fills", fills);
  EXPECT_GT(widened, 0) << "no pair needed a widened walk in " << fills << " fills";
}

}  // namespace
}  // namespace chaoreo
