// FrameSpan: half-open [begin, end).

#include "core/util/frame_span.h"

#include <gtest/gtest.h>

namespace chaoreo {
namespace {

TEST(FrameSpan, IsHalfOpen) {
  const FrameSpan s{10, 13};
  EXPECT_EQ(s.length(), 3);
  EXPECT_FALSE(s.empty());
  EXPECT_TRUE(s.contains(10));
  EXPECT_TRUE(s.contains(12));
  EXPECT_FALSE(s.contains(13));
  EXPECT_FALSE(s.contains(9));
}

TEST(FrameSpan, EmptyAndReversedHaveNoFrames) {
  EXPECT_TRUE((FrameSpan{5, 5}).empty());
  EXPECT_EQ((FrameSpan{5, 5}).length(), 0);
  EXPECT_TRUE((FrameSpan{7, 3}).empty());
  EXPECT_EQ((FrameSpan{7, 3}).length(), 0);
}

TEST(FrameSpan, TouchingSpansDoNotOverlap) {
  EXPECT_FALSE((FrameSpan{0, 10}).overlaps({10, 20}));
  EXPECT_TRUE((FrameSpan{0, 11}).overlaps({10, 20}));
  EXPECT_TRUE((FrameSpan{12, 14}).overlaps({10, 20}));
  EXPECT_FALSE((FrameSpan{3, 3}).overlaps({0, 10}));  // an empty span holds no frame
}

}  // namespace
}  // namespace chaoreo
