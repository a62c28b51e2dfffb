#include "core/grammar/posture_sample.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/grammar/grammar_test_clips.h"

namespace chaoreo {
namespace {

using testing::chainClip;

// Joint 0's rotation in chainClip is a function of the frame, so a sampled rotation says
// which frame of the stream it came from: clip c (phase c * 1000) frame f -> t = c * 1000 + f.
long long streamFrame(const Eigen::Quaterniond& q) {
  // chainClip: root = AngleAxis(1.5 sin(t * step), Y) with step = 3e-5 (t * step < 1.2,
  // where sin is invertible).
  const double angle = 2.0 * std::atan2(q.y(), q.w());
  return std::llround(std::asin(angle / 1.5) / 3e-5);
}

std::vector<Clip> stream(int clips, int frames) {
  std::vector<Clip> out;
  for (int c = 0; c < clips; ++c) out.push_back(chainClip("c", frames, c * 1000.0, 3e-5));
  return out;
}

TEST(PostureSampleTest, HoldsTheWholeStreamInOrderWhileItFits) {
  PostureSample sample({0, 1}, 700, 3);
  const Clip a = chainClip("a", 400);
  const Clip b = chainClip("b", 300, 17.0);
  sample.add(a);
  sample.add(b);
  ASSERT_TRUE(sample.complete());
  ASSERT_EQ(sample.size(), 700);
  EXPECT_EQ(sample.clipFrames(), (std::vector<int>{400, 300}));
  for (int f = 0; f < 300; ++f) {
    EXPECT_EQ(sample.samples(1)[400 + f].coeffs(), b.motion.rotation(1, f).normalized().coeffs());
  }
  EXPECT_EQ(sample.samples(0)[123].coeffs(), a.motion.rotation(0, 123).normalized().coeffs());
}

TEST(PostureSampleTest, StaysBoundedAndDrawsUniformlyFromTheWholeStream) {
  const std::vector<Clip> clips = stream(40, 1000);  // 40,000 frames through 1,000 places
  PostureSample sample({0}, 1000, 7);
  for (const Clip& c : clips) sample.add(c);
  EXPECT_FALSE(sample.complete());
  EXPECT_EQ(sample.framesSeen(), 40'000);
  ASSERT_EQ(sample.size(), 1000);
  // Each quarter of the stream should hold ~250 of the sample (binomial sd ~14); keeping the
  // first frames, or the last ones, fails this.
  std::vector<int> quarters(4, 0);
  for (const Eigen::Quaterniond& q : sample.samples(0)) {
    const long long t = streamFrame(q);
    ASSERT_GE(t, 0);
    ASSERT_LT(t, 40'000);
    ++quarters[static_cast<std::size_t>(t / 10'000)];
  }
  for (int n : quarters) {
    EXPECT_GT(n, 180) << "quarters " << quarters[0] << " " << quarters[1] << " " << quarters[2];
    EXPECT_LT(n, 320);
  }
}

TEST(PostureSampleTest, SameSeedSameSampleAnotherSeedAnother) {
  const std::vector<Clip> clips = stream(10, 500);
  PostureSample a({0}, 300, 11), b({0}, 300, 11), c({0}, 300, 12);
  for (const Clip& clip : clips) {
    a.add(clip);
    b.add(clip);
    c.add(clip);
  }
  int differ = 0;
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(a.samples(0)[i].coeffs(), b.samples(0)[i].coeffs());
    if (a.samples(0)[i].coeffs() != c.samples(0)[i].coeffs()) ++differ;
  }
  EXPECT_GT(differ, 100);
  EXPECT_THROW(PostureSample({0}, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
