#include "core/grammar/label_carry.h"

#include <gtest/gtest.h>

namespace chaoreo {
namespace {

Eigen::Quaterniond aboutX(double degrees) {
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(degrees * 3.141592653589793 / 180.0, Eigen::Vector3d::UnitX()));
}

TEST(LabelCarryTest, EachLabelGoesToTheNearestNewState) {
  const Vocabulary from({aboutX(0), aboutX(30), aboutX(60), aboutX(90)},
                        {"neutral", "", "passe", "high"});
  Vocabulary to({aboutX(88), aboutX(2), aboutX(45), aboutX(63)});
  const std::vector<LostLabel> lost = carryLabels("knee", from, to, 8.0);
  EXPECT_TRUE(lost.empty());
  EXPECT_EQ(to.label(0), "high");
  EXPECT_EQ(to.label(1), "neutral");
  EXPECT_EQ(to.label(2), "");  // 30 was not labelled, 45 is 15 from 60
  EXPECT_EQ(to.label(3), "passe");
}

TEST(LabelCarryTest, SaysWhichLabelsCouldNotBeCarried) {
  const Vocabulary from({aboutX(0), aboutX(6), aboutX(60)}, {"a", "b", "c"});
  Vocabulary to({aboutX(5), aboutX(40)});
  const std::vector<LostLabel> lost = carryLabels("knee", from, to, 8.0);
  EXPECT_EQ(to.label(0), "b");  // 1 degree beats 5 degrees
  EXPECT_EQ(to.label(1), "");
  ASSERT_EQ(lost.size(), 2u);
  EXPECT_EQ(lost[0].label, "c");  // 20 degrees from the nearest state
  EXPECT_FALSE(lost[0].taken);
  EXPECT_NEAR(lost[0].angleDeg, 20.0, 1e-6);
  EXPECT_EQ(lost[1].label, "a");  // its state went to "b"
  EXPECT_TRUE(lost[1].taken);
  EXPECT_EQ(lost[1].joint, "knee");
}

TEST(LabelCarryTest, KeepsLabelsTheNewVocabularyHasAndLosesAllOnAnEmptyOne) {
  const Vocabulary from({aboutX(0)}, {"a"});
  Vocabulary to({aboutX(1)}, {"mine"});
  ASSERT_EQ(carryLabels("knee", from, to, 8.0).size(), 1u);
  EXPECT_EQ(to.label(0), "mine");
  Vocabulary same({aboutX(1)}, {"a"});
  EXPECT_TRUE(carryLabels("knee", from, same, 8.0).empty());
  Vocabulary none;
  EXPECT_EQ(carryLabels("knee", from, none, 8.0).size(), 1u);
}

}  // namespace
}  // namespace chaoreo
