// Every real BVH file of the shared corpus loads, and round-trips through our writer.

#include <gtest/gtest.h>

#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/motion/forward_kinematics.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

TEST(BvhCorpus, EveryFileLoads) {
  const auto files = testing::corpusBvhFiles();
  ASSERT_GE(files.size(), 17u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const BvhDocument doc = readBvhDocument(path);
    EXPECT_GT(doc.frameCount, 0);
    EXPECT_GT(doc.skeleton.jointCount(), 1);
    EXPECT_EQ(doc.values.size(), static_cast<std::size_t>(doc.frameCount) * doc.skeleton.channelCount());
    const bool expectWarning = path.filename() == "Boxing_Toes.bvh";
    EXPECT_EQ(doc.warnings.empty(), !expectWarning);
    const Clip clip = clipFromBvh(doc);
    // Unit quaternions, sign-continuous.
    for (int j = 0; j < clip.motion.jointCount(); ++j) {
      const auto track = clip.motion.rotations(j);
      for (std::size_t f = 0; f < track.size(); ++f) {
        ASSERT_NEAR(track[f].norm(), 1.0, 1e-9);
        if (f > 0) {
          ASSERT_GE(track[f - 1].dot(track[f]), 0.0);
        }
      }
    }
  }
}

TEST(BvhCorpus, BoxingToesKeepsEveryRow) {
  const BvhDocument doc = readBvhDocument(testing::corpusFile("parser-cases/Boxing_Toes.bvh"));
  EXPECT_EQ(doc.frameCount, 3070);
  ASSERT_EQ(doc.warnings.size(), 1u);
}

TEST(BvhCorpus, MocapBankLfAndCrlfAreIdentical) {
  const BvhDocument lf = readBvhDocument(testing::corpusFile("parser-cases/test_mocapbank_lf.bvh"));
  const BvhDocument crlf = readBvhDocument(testing::corpusFile("parser-cases/test_mocapbank_crlf.bvh"));
  EXPECT_EQ(lf.values, crlf.values);
  EXPECT_EQ(lf.frameTime, crlf.frameTime);
  ASSERT_EQ(lf.skeleton.jointCount(), crlf.skeleton.jointCount());
  for (int j = 0; j < lf.skeleton.jointCount(); ++j) {
    EXPECT_EQ(lf.skeleton.joints[j].name, crlf.skeleton.joints[j].name);
    EXPECT_EQ(lf.skeleton.joints[j].offset, crlf.skeleton.joints[j].offset);
    EXPECT_EQ(lf.skeleton.joints[j].channels, crlf.skeleton.joints[j].channels);
  }
}

TEST(BvhCorpus, MixedRotationOrdersIn131_03) {
  const BvhDocument doc = readBvhDocument(testing::corpusFile("parser-cases/131_03.bvh"));
  int zyx = 0, zxy = 0;
  for (const Joint& j : doc.skeleton.joints) {
    const std::string order = rotationOrderName(j.channels);
    zyx += order == "ZYX";
    zxy += order == "ZXY";
  }
  EXPECT_EQ(zyx, 19);
  EXPECT_EQ(zxy, 12);
  EXPECT_DOUBLE_EQ(doc.frameTime, 0.0083333);
}

TEST(BvhCorpus, ConventionDetection) {
  const auto dance = readBvhDocument(testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh"));
  const auto guess = detectPositionConvention(dance);
  EXPECT_EQ(guess.convention, PositionConvention::Additive);
  EXPECT_FALSE(guess.conventionsAgree);
  const auto salsa = readBvhDocument(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
  EXPECT_TRUE(detectPositionConvention(salsa).conventionsAgree);
}

// read -> write -> read reproduces every channel value (1e-4), for every corpus file.
TEST(BvhCorpus, DocumentRoundTrip) {
  for (const auto& path : testing::corpusBvhFiles()) {
    SCOPED_TRACE(path.string());
    const BvhDocument a = readBvhDocument(path);
    const BvhDocument b = parseBvh(formatBvh(a), "roundtrip.bvh");
    ASSERT_EQ(a.values.size(), b.values.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i) worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
    EXPECT_LE(worst, 1e-4);
    EXPECT_NEAR(a.frameTime, b.frameTime, 1e-7);
    ASSERT_EQ(a.skeleton.jointCount(), b.skeleton.jointCount());
    EXPECT_EQ(a.skeleton.endSites.size(), b.skeleton.endSites.size());
    for (int j = 0; j < a.skeleton.jointCount(); ++j) {
      EXPECT_EQ(a.skeleton.joints[j].channels, b.skeleton.joints[j].channels);
      EXPECT_EQ(a.skeleton.joints[j].parent, b.skeleton.joints[j].parent);
    }
  }
}

// Clip -> channels -> clip reproduces world positions (Euler angles are re-derived from
// quaternions, so values may differ by 360° wraps while the motion is the same).
TEST(BvhCorpus, ClipRoundTripKeepsWorldPositions) {
  for (const char* rel : {"cmu-salsa-beemsoft/60_10_scaled.bvh", "cmu-modern-dance-iclone/005_16.bvh",
                          "parser-cases/131_03.bvh", "parser-cases/sinusoidal.bvh"}) {
    SCOPED_TRACE(rel);
    const Clip a = loadBvh(testing::corpusFile(rel));
    const Clip b = clipFromBvh(parseBvh(formatBvh(bvhFromClip(a)), "rt.bvh"),
                               {.positionConvention = a.skeleton.positionConvention});
    const double tolerance = 1e-4 * a.skeleton.restHeight();
    ASSERT_EQ(a.motion.frameCount(), b.motion.frameCount());
    for (int f = 0; f < a.motion.frameCount(); f += 7) {
      const auto pa = forwardKinematics(a.skeleton, a.motion.posture(a.skeleton, f));
      const auto pb = forwardKinematics(b.skeleton, b.motion.posture(b.skeleton, f));
      for (std::size_t j = 0; j < pa.jointPositions.size(); ++j) {
        ASSERT_LE((pa.jointPositions[j] - pb.jointPositions[j]).norm(), tolerance) << "frame " << f << " joint " << j;
      }
    }
  }
}

}  // namespace
}  // namespace chaoreo
