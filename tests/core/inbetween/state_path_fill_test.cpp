#include "core/inbetween/state_path_fill.h"

#include <gtest/gtest.h>

#include "tests/core/search/tiny_grammar.h"
#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::makeTinyGrammar;
using testing::rotationAbout;

// Two joints rotating about z in 20 degree states (tiny_grammar.h).
GrammarModel twoJoints() {
  std::vector<std::vector<std::vector<int>>> sequences{{{0, 1, 2, 3, 4, 3, 2, 1, 0}},
                                                       {{0, 0, 1, 1, 2, 2, 1, 1, 0}}};
  return makeTinyGrammar({5, 3}, sequences);
}

Motion gapMotion(const GrammarModel& model, int frames, const Eigen::Quaterniond& first,
                 const Eigen::Quaterniond& last) {
  Motion m(model.skeleton(), frames, 1.0 / 30.0);
  for (int j = 0; j < 2; ++j) {
    m.rotation(j, 0) = first;
    m.rotation(j, frames - 1) = last;
  }
  return m;
}

TEST(StatePathFill, FollowsThePathAndMeetsBothEndsExactly) {
  const GrammarModel model = twoJoints();
  const std::vector<std::vector<int>> path{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}};
  // Ends 5 degrees off the states, as snapped corpus frames are.
  Motion m = gapMotion(model, 9, rotationAbout(Eigen::Vector3d::UnitZ(), 5.0),
                       rotationAbout(Eigen::Vector3d::UnitZ(), 85.0));
  m.rotation(1, 8) = rotationAbout(Eigen::Vector3d::UnitZ(), 45.0);
  PathFillOptions options;
  options.smoothingPasses = 0;
  fillGapFromStatePath(model, path, m, {.before = 0, .after = 8}, options);
  // Joint 0: states 0..80 degrees plus an offset blending from +5 to +5: frame f at 5 + 10 f.
  for (int f = 1; f < 8; ++f) {
    EXPECT_NEAR(m.rotation(0, f).angularDistance(rotationAbout(Eigen::Vector3d::UnitZ(), 5.0 + 10.0 * f)), 0.0, 1e-9) << f;
  }
  // Joint 1 goes 0, 0, 20, 20, 40 with an offset from +5 to +5: the middle frame is at 25.
  EXPECT_NEAR(m.rotation(1, 4).angularDistance(rotationAbout(Eigen::Vector3d::UnitZ(), 25.0)), 0.0, 1e-9);
  for (int f = 1; f < 8; ++f) EXPECT_GE(m.rotation(0, f).dot(m.rotation(0, f - 1)), 0.0);
}

TEST(StatePathFill, ResamplesAShortPathToManyFrames) {
  const GrammarModel model = twoJoints();
  const std::vector<std::vector<int>> path{{0, 0}, {2, 1}};
  Motion m = gapMotion(model, 21, rotationAbout(Eigen::Vector3d::UnitZ(), 0.0),
                       rotationAbout(Eigen::Vector3d::UnitZ(), 40.0));
  m.rotation(1, 20) = rotationAbout(Eigen::Vector3d::UnitZ(), 20.0);
  fillGapFromStatePath(model, path, m, {.before = 0, .after = 20});
  for (int f = 1; f < 20; ++f) {
    EXPECT_NEAR(m.rotation(0, f).angularDistance(rotationAbout(Eigen::Vector3d::UnitZ(), 2.0 * f)), 0.0, 1e-9) << f;
  }
}

TEST(StatePathFill, CarriesTheRootSmoothlyWithItsVelocity) {
  // The tiny grammar's skeleton has no translation track: a one-state grammar on the leg
  // skeleton, whose root moves in a straight line the Hermite root must reproduce exactly.
  std::vector<std::vector<std::vector<int>>> sequences(4, {{0, 0, 0}});
  std::vector<int> counts(4, 1);
  Skeleton s = testing::oneLeg();
  const JointMask mask = JointMask::all(s);
  std::vector<Vocabulary> vocabularies(4, Vocabulary({Eigen::Quaterniond::Identity()}));
  std::vector<TransitionGraph> graphs;
  for (int j = 0; j < 4; ++j) graphs.push_back(TransitionGraph::fromSequences(1, sequences[j], {}));
  const GrammarModel leg(s, mask, vocabularies, graphs,
                         InfluenceDiagram::fromStates(InfluenceTopology::fromSkeleton(s, mask), sequences, counts),
                         std::vector<JointTrainingStats>(4), TrainingSettings{});
  Motion m(s, 10, 1.0 / 30.0);
  for (int f = 0; f < 10; ++f) m.translations(0)[f] = Eigen::Vector3d(0.1 * f, 1.0, 0.0);
  for (int f = 3; f < 7; ++f) m.translations(0)[f] = Eigen::Vector3d(9, 9, 9);
  PathFillOptions options;
  options.plantTolerance = 0.0;
  fillGapFromStatePath(leg, std::vector<std::vector<int>>{{0, 0, 0, 0}}, m, {.before = 2, .after = 7}, options);
  for (int f = 3; f < 7; ++f) EXPECT_TRUE(m.translations(0)[f].isApprox(Eigen::Vector3d(0.1 * f, 1.0, 0.0))) << f;
}

TEST(StatePathFill, RejectsBadInput) {
  const GrammarModel model = twoJoints();
  Motion m = gapMotion(model, 5, Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity());
  EXPECT_THROW(fillGapFromStatePath(model, std::vector<std::vector<int>>{}, m, {.before = 0, .after = 4}),
               std::invalid_argument);
  EXPECT_THROW(fillGapFromStatePath(model, std::vector<std::vector<int>>{{0}}, m, {.before = 0, .after = 4}),
               std::invalid_argument);
  EXPECT_THROW(fillGapFromStatePath(model, std::vector<std::vector<int>>{{0, 0}}, m, {.before = 0, .after = 5}),
               std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
