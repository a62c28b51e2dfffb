#include "core/io/export_clip.h"

#include <gtest/gtest.h>

#include <atomic>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/io/bvh_import.h"
#include "core/io/bvh_writer.h"
#include "core/io/export_prepare.h"
#include "core/io/export_resample.h"
#include "core/io/file_error.h"
#include "core/motion/forward_kinematics.h"
#include "tests/core/io/export_roundtrip.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::corpusFile;
using testing::exportOptions;
using testing::worldPositionGap;

using ExportClipTest = testing::ExportTestFolder;

Clip salsa() {
  return loadBvh(corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh"));
}
Clip modern() {
  return loadBvh(corpusFile("cmu-modern-dance-iclone/005_02.bvh"));
}

TEST_F(ExportClipTest, BvhRoundTripReproducesWorldPositionsOfEveryDanceClip) {
  for (const char* name :
       {"cmu-salsa-beemsoft/61_10_scaled.bvh", "cmu-modern-dance-iclone/005_11.bvh"}) {
    const Clip clip = loadBvh(corpusFile(name));
    const fs::path out = dir_ / "out.bvh";
    const ExportResult result = exportClip(clip, out);
    EXPECT_EQ(result.format, ExportFormat::Bvh);
    EXPECT_EQ(result.frames, clip.motion.frameCount());
    const Clip back = loadBvh(out);
    const auto gap = worldPositionGap(clip, back);
    EXPECT_LT(gap.worst, 1e-4 * clip.skeleton.restHeight()) << name << ": " << gap.where;
  }
}

TEST_F(ExportClipTest, BvhWithRangeScaleAndRotationOrderMatchesThePreparedClip) {
  const Clip clip = modern();
  const ExportOptions options = exportOptions([&](ExportOptions& o) {
    o.range = FrameSpan{10, 110};
    o.scale = 0.01;
    o.rotationOrder = "XYZ";
  });
  const fs::path out = dir_ / "range.bvh";
  exportClip(clip, out, options);
  const Clip back = loadBvh(out);
  ASSERT_EQ(back.motion.frameCount(), 100);
  for (const Joint& joint : back.skeleton.joints) {
    std::string order;
    for (Channel c : joint.channels) {
      if (isRotation(c)) order += "XYZ"[axisOf(c)];
    }
    EXPECT_EQ(order, "XYZ") << joint.name;
  }
  const Clip expected = prepareClipForExport(clip, options);
  const auto gap = worldPositionGap(expected, back);
  EXPECT_LT(gap.worst, 1e-4 * expected.skeleton.restHeight()) << gap.where;
  // Frame 0 of the export is frame 10 of the source, scaled.
  const WorldPose source = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 10));
  const WorldPose exported =
      forwardKinematics(back.skeleton, back.motion.posture(back.skeleton, 0));
  EXPECT_NEAR((exported.jointPositions[5] - 0.01 * source.jointPositions[5]).norm(), 0.0,
              1e-4 * expected.skeleton.restHeight());
}

TEST_F(ExportClipTest, ResamplingKeepsTheSpanAndInterpolatesBetweenFrames) {
  Clip clip = sliceClip(salsa(), 0, 241);
  clip.motion.setFrameTime(1.0 / 120.0);  // the file's 0.008333 is rounded; make it 2 s exactly
  const Clip half = resampleClip(clip, 60.0);
  ASSERT_EQ(half.motion.frameCount(), 121);
  EXPECT_DOUBLE_EQ(half.motion.frameTime(), 1.0 / 60.0);
  // Every second source frame is hit exactly.
  EXPECT_LT(worldPositionGap(sliceClip(half, 10, 11), sliceClip(clip, 20, 21)).worst, 1e-9);
  // At 80 fps frame 1 falls halfway between source frames 1 and 2.
  const Clip odd = resampleClip(clip, 80.0);
  const auto& q = odd.motion.rotation(0, 1);
  const auto& a = clip.motion.rotation(0, 1);
  const auto& b = clip.motion.rotation(0, 2);
  EXPECT_NEAR(q.angularDistance(a), q.angularDistance(b), 1e-9);
  EXPECT_NEAR(q.angularDistance(a) * 2.0, a.angularDistance(b), 1e-9);
}

TEST_F(ExportClipTest, ZUpClipIsTurnedToYUp) {
  Clip clip = sliceClip(salsa(), 0, 5);
  const double height = clip.skeleton.restHeight();
  const Clip turned =
      prepareClipForExport(clip, exportOptions([&](ExportOptions& o) { o.sourceUp = UpAxis::Z; }));
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    const WorldPose a = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 4));
    const WorldPose b =
        forwardKinematics(turned.skeleton, turned.motion.posture(turned.skeleton, 4));
    const Eigen::Vector3d& p = a.jointPositions[j];
    EXPECT_LT((b.jointPositions[j] - Eigen::Vector3d(p.x(), p.z(), -p.y())).norm(), 1e-9 * height);
  }
}

TEST_F(ExportClipTest, BadOptionsAndFileTypesAreRefusedWithoutWriting) {
  const Clip clip = sliceClip(salsa(), 0, 10);
  const auto emptyRange = exportOptions([](ExportOptions& o) { o.range = FrameSpan{5, 5}; });
  const auto pastTheEnd = exportOptions([](ExportOptions& o) { o.range = FrameSpan{0, 11}; });
  const auto noRate = exportOptions([](ExportOptions& o) { o.framesPerSecond = 0.0; });
  const auto negativeScale = exportOptions([](ExportOptions& o) { o.scale = -1.0; });
  const auto mesh = exportOptions([](ExportOptions& o) { o.mesh = true; });
  const auto order = exportOptions([](ExportOptions& o) { o.rotationOrder = "ZXY"; });
  EXPECT_THROW(exportClip(clip, dir_ / "a.bvh", emptyRange), std::invalid_argument);
  EXPECT_THROW(exportClip(clip, dir_ / "a.bvh", pastTheEnd), std::invalid_argument);
  EXPECT_THROW(exportClip(clip, dir_ / "a.bvh", noRate), std::invalid_argument);
  EXPECT_THROW(exportClip(clip, dir_ / "a.bvh", negativeScale), std::invalid_argument);
  EXPECT_THROW(exportClip(clip, dir_ / "a.bvh", mesh), std::invalid_argument);
  EXPECT_THROW(exportClip(clip, dir_ / "a.glb", order), std::invalid_argument);
  EXPECT_THROW(exportClip(clip, dir_ / "a.fbx"), FileError);
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_THROW(exportClip(clip, dir_ / "missing-folder" / "a.glb"), FileError);
}

TEST_F(ExportClipTest, BvhTextKeepsSixDecimalsAndRefusesNonFiniteValues) {
  const Clip clip = sliceClip(salsa(), 0, 2);
  BvhDocument doc = bvhFromClip(clip);
  doc.values[0] = -1234.5678904;  // rounds to 6 decimals
  doc.values[1] = 0.0000004;      // rounds to zero
  const std::string text = formatBvh(doc);
  EXPECT_NE(text.find("\n-1234.567890 0.000000 "), std::string::npos);
  doc.values[2] = std::nan("");
  EXPECT_THROW(formatBvh(doc), std::invalid_argument);
}

TEST_F(ExportClipTest, ReportsProgressAndStopsWhenCancelled) {
  const Clip clip = sliceClip(salsa(), 0, 50);
  std::vector<double> fractions;
  Progress progress;
  progress.onProgress = [&](double fraction, std::string_view) { fractions.push_back(fraction); };
  const ExportResult result = exportClip(clip, dir_ / "p.gltf", {}, progress);
  ASSERT_GE(fractions.size(), 3u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  ASSERT_EQ(result.files.size(), 2u);
  EXPECT_EQ(result.files[0].extension(), ".bin");

  std::atomic<bool> cancel{true};
  progress.cancelRequested = &cancel;
  EXPECT_THROW(exportClip(clip, dir_ / "c.glb", {}, progress), Cancelled);
  EXPECT_FALSE(fs::exists(dir_ / "c.glb"));
}

}  // namespace
}  // namespace chaoreo
