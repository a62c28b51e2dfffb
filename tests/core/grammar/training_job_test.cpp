#include "core/grammar/training_job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "core/io/bvh_import.h"
#include "tests/core/grammar/grammar_test_clips.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

using testing::chainClip;

Corpus chainCorpus() {
  return Corpus({chainClip("a", 400), chainClip("b", 300, 17.0)});
}

TEST(CorpusTest, RejectsClipsWithDifferentSkeletonsNamingTheDifference) {
  Clip other = chainClip("other", 10);
  other.skeleton.joints[2].name = "forearm";
  try {
    Corpus({chainClip("a", 10), other});
    FAIL() << "expected a skeleton mismatch";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("other"), std::string::npos) << message;
    EXPECT_NE(message.find("forearm"), std::string::npos) << message;
  }
  EXPECT_THROW(Corpus(std::vector<Clip>{}), std::invalid_argument);
}

TEST(TrainingJobTest, TrainsEveryJointAndMarksTheStaticOne) {
  const Corpus corpus = chainCorpus();
  const TrainingResult result = TrainingJob{&corpus, {}, {}}.run();
  const GrammarModel& model = result.model;
  EXPECT_FALSE(model.stats(0).isStatic);
  EXPECT_FALSE(model.stats(1).isStatic);
  EXPECT_TRUE(model.stats(2).isStatic);
  EXPECT_EQ(model.stateCount(2), 1);
  EXPECT_DOUBLE_EQ(model.graph(2).weight(0, 0), 0.0);  // counted self-loop, the only edge
  for (int j = 0; j < 3; ++j) EXPECT_LE(model.stats(j).error.p95Deg, 8.0 + 1e-9);
  EXPECT_EQ(model.stats(1).samples, 700);
  // Snapping a corpus posture gives the state training assigned.
  const Posture p = corpus.clips()[0].motion.posture(corpus.skeleton(), 123);
  const std::vector<int> states = model.snapPosture(p);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[1], model.vocabulary(1).nearest(p.rotations[1]));
  EXPECT_EQ(model.modelledJoints(), (std::vector<int>{0, 1, 2}));
}

TEST(TrainingJobTest, DeterministicForAFixedSeedWhateverTheThreadCount) {
  const Corpus corpus = chainCorpus();
  TrainingOptions one;
  one.threads = 1;
  one.vocabulary.seed = 9;
  TrainingOptions two = one;
  two.threads = 2;
  const GrammarModel a = TrainingJob{&corpus, one, {}}.run().model;
  const GrammarModel b = TrainingJob{&corpus, two, {}}.run().model;
  for (int j = 0; j < 3; ++j) {
    ASSERT_EQ(a.stateCount(j), b.stateCount(j));
    for (int s = 0; s < a.stateCount(j); ++s) {
      EXPECT_EQ(a.stateRotation(j, s).coeffs(), b.stateRotation(j, s).coeffs());
    }
    EXPECT_EQ(a.graph(j).edgeCount(), b.graph(j).edgeCount());
  }
}

TEST(TrainingJobTest, MaskLeavesJointsOutAndReparentsTheInfluenceTree) {
  const Corpus corpus = chainCorpus();
  TrainingOptions options;
  options.maskedJoints = {"upper"};
  const GrammarModel model = TrainingJob{&corpus, options, {}}.run().model;
  EXPECT_FALSE(model.isModelled(1));
  EXPECT_EQ(model.snap(1, Eigen::Quaterniond::Identity()), kUnmodelledState);
  EXPECT_EQ(model.stateCount(1), 0);
  EXPECT_THROW(model.vocabulary(1), std::out_of_range);
  EXPECT_EQ(model.influence().parentOf(2), 0);  // lower hangs from root now
  options.maskedJoints = {"elbow"};
  EXPECT_THROW((TrainingJob{&corpus, options, {}}.run()), std::invalid_argument);
}

TEST(TrainingJobTest, FixedVocabularyReplacesTheLearnedOne) {
  const Corpus corpus = chainCorpus();
  TrainingOptions options;
  options.fixedVocabularies["upper"] =
      Vocabulary({Eigen::Quaterniond::Identity(),
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitX()))},
                 {"neutral", "forward"});
  const GrammarModel model = TrainingJob{&corpus, options, {}}.run().model;
  EXPECT_EQ(model.stateCount(1), 2);
  EXPECT_EQ(model.vocabulary(1).label(1), "forward");
}

// Retraining with every joint's vocabulary kept (what a rename in the vocabulary editor does)
// still knows which joints never moved.
TEST(TrainingJobTest, FixedVocabulariesKeepTheStaticJointsStatic) {
  const Corpus corpus = chainCorpus();
  const GrammarModel learned = TrainingJob{&corpus, {}, {}}.run().model;
  TrainingOptions options;
  options.fixedVocabularies = vocabulariesOf(learned);
  const GrammarModel kept = TrainingJob{&corpus, options, {}}.run().model;
  for (int j = 0; j < 3; ++j) EXPECT_EQ(kept.stats(j).isStatic, learned.stats(j).isStatic) << j;
  EXPECT_TRUE(kept.stats(2).isStatic);
  // Given several states, the joint that never moved is no longer a one-state static joint.
  options.fixedVocabularies["lower"] =
      Vocabulary({Eigen::Quaterniond::Identity(),
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))});
  const GrammarModel library = TrainingJob{&corpus, options, {}}.run().model;
  EXPECT_FALSE(library.stats(2).isStatic);
}

// Training again carries the labels to the new states, and says which it could not carry.
TEST(TrainingJobTest, CarriesLabelsOfThePreviousModel) {
  const Corpus corpus = chainCorpus();
  const GrammarModel first = TrainingJob{&corpus, {}, {}}.run().model;
  VocabularySet labelled = vocabulariesOf(first);
  labelled.at("upper").setLabel(0, "passe");
  labelled.at("root").setLabel(1, "facing");
  TrainingOptions options;
  options.carriedLabels = labelled;
  const TrainingResult same = TrainingJob{&corpus, options, {}}.run();
  EXPECT_TRUE(same.lostLabels.empty());
  EXPECT_EQ(same.model.vocabulary(1).label(0), "passe");  // unchanged vocabulary: same state
  EXPECT_EQ(same.model.vocabulary(0).label(1), "facing");

  options.vocabulary.seed = 77;  // other states: the label goes to the nearest
  const TrainingResult other = TrainingJob{&corpus, options, {}}.run();
  const Vocabulary& upper = other.model.vocabulary(1);
  const Snap nearest = upper.snap(first.vocabulary(1).state(0));
  ASSERT_LE(nearest.angle * 180 / 3.141592653589793, options.vocabulary.errorBoundDeg);
  EXPECT_EQ(upper.label(nearest.state), "passe");

  options.vocabulary.seed = 1;
  options.maskedJoints = {"upper"};
  const TrainingResult masked = TrainingJob{&corpus, options, {}}.run();
  ASSERT_EQ(masked.lostLabels.size(), 1u);
  EXPECT_EQ(masked.lostLabels[0].joint, "upper");
  EXPECT_EQ(masked.lostLabels[0].label, "passe");
  EXPECT_EQ(masked.model.vocabulary(0).label(1), "facing");
}

TEST(TrainingJobTest, ReportsProgressAndHonoursCancellation) {
  const Corpus corpus = chainCorpus();
  std::vector<double> fractions;
  Progress progress;
  progress.onProgress = [&](double f, std::string_view) { fractions.push_back(f); };
  TrainingJob{&corpus, {}, progress}.run();
  ASSERT_FALSE(fractions.empty());
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end())) << ::testing::PrintToString(fractions);

  std::atomic<bool> cancel{true};
  Progress cancelled;
  cancelled.cancelRequested = &cancel;
  EXPECT_THROW((TrainingJob{&corpus, {}, cancelled}.run()), Cancelled);
}

TEST(TrainingJobTest, InfluenceTablesAreConditionalFrequencies) {
  const Corpus corpus = chainCorpus();
  const GrammarModel model = TrainingJob{&corpus, {}, {}}.run().model;
  // Each row of P(upper | root = q) sums to one and its counts to the frames root spent in q.
  std::vector<long long> framesInState(model.stateCount(0), 0);
  for (const Clip& clip : corpus.clips()) {
    for (const auto& q : clip.motion.rotations(0)) ++framesInState[model.snap(0, q)];
  }
  for (int q = 0; q < model.stateCount(0); ++q) {
    double sum = 0;
    long long count = 0;
    for (const ConditionalEntry& e : model.influence().childGiven(1, q)) {
      sum += e.probability;
      count += e.count;
    }
    EXPECT_EQ(count, framesInState[q]);
    if (count > 0) {
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
}

TEST(TrainingJobTest, SalsaMeetsTheErrorBoundWithinFourHundredStates) {
  std::vector<Clip> clips;
  for (const char* name :
       {"60_01_scaled.bvh", "60_10_scaled.bvh", "61_01_scaled.bvh", "61_10_scaled.bvh"}) {
    clips.push_back(loadBvh(testing::corpusFile(std::string("cmu-salsa-beemsoft/") + name)));
  }
  const Corpus corpus(std::move(clips));
  const GrammarModel model = TrainingJob{&corpus, {}, {}}.run().model;
  for (int j = 0; j < model.jointCount(); ++j) {
    SCOPED_TRACE(model.skeleton().joints[j].name);
    EXPECT_LE(model.stateCount(j), 400);
    if (!model.stats(j).isStatic) {
      EXPECT_LE(model.stats(j).error.p95Deg, 10.0);
    }
  }
}

}  // namespace
}  // namespace chaoreo
