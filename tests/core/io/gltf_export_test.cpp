// glTF export: structure of the document (read back with tinygltf) and round trips through
// Assimp that must reproduce every joint's world position.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "core/io/assimp_import.h"
#include "core/io/bvh_import.h"
#include "core/io/export_clip.h"
#include "core/io/export_prepare.h"
#include "core/io/gltf_model.h"
#include "core/io/gltf_writer.h"
#include "core/io/text_file.h"
#include "tests/core/io/export_roundtrip.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::corpusFile;
using testing::exportOptions;
using testing::worldPositionGap;

using GltfExportTest = testing::ExportTestFolder;

// The first `frames` frames (or all, if the take is shorter) of a shared dance clip.
Clip firstFrames(const char* file, int frames) {
  const Clip clip = loadBvh(corpusFile(file));
  return sliceClip(clip, 0, std::min(frames, clip.motion.frameCount()));
}
Clip salsa(int frames) { return firstFrames("cmu-salsa-beemsoft/60_10_scaled.bvh", frames); }
Clip modern(int frames) { return firstFrames("cmu-modern-dance-iclone/005_16.bvh", frames); }

TEST_F(GltfExportTest, ModelHasOneRootNodeJointHierarchyAndTimedChannels) {
  const Clip clip = modern(40);
  const tinygltf::Model model = gltfModelFromClip(clip);
  ASSERT_EQ(model.scenes.size(), 1u);
  ASSERT_EQ(model.scenes[0].nodes, std::vector<int>{0});
  const int joints = clip.skeleton.jointCount();
  ASSERT_EQ(model.nodes.size(),
            static_cast<std::size_t>(1 + joints) + clip.skeleton.endSites.size());
  for (int j = 0; j < joints; ++j) {
    const int parent = clip.skeleton.joints[j].parent;
    const auto& siblings = model.nodes[parent < 0 ? 0 : gltfJointNode(parent)].children;
    EXPECT_NE(std::find(siblings.begin(), siblings.end(), gltfJointNode(j)), siblings.end()) << j;
    EXPECT_EQ(model.nodes[gltfJointNode(j)].name, clip.skeleton.joints[j].name);
  }
  ASSERT_EQ(model.animations.size(), 1u);
  const auto& animation = model.animations[0];
  int translations = 0;
  for (int j = 0; j < joints; ++j) translations += clip.motion.hasTranslation(j) ? 1 : 0;
  EXPECT_EQ(animation.channels.size(), static_cast<std::size_t>(joints + translations));
  const tinygltf::Accessor& times = model.accessors[animation.samplers[0].input];
  EXPECT_EQ(times.count, 40u);
  EXPECT_DOUBLE_EQ(times.minValues[0], 0.0);
  EXPECT_NEAR(times.maxValues[0], 39 * clip.motion.frameTime(), 1e-6);
  EXPECT_TRUE(model.meshes.empty());
}

TEST_F(GltfExportTest, MeshIsSkinnedToEveryJointWithValidBounds) {
  const Clip clip = salsa(5);
  const tinygltf::Model model = gltfModelFromClip(clip, {.mesh = true});
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.skins.size(), 1u);
  EXPECT_EQ(model.skins[0].joints.size(), static_cast<std::size_t>(clip.skeleton.jointCount()));
  ASSERT_EQ(model.scenes[0].nodes.size(), 2u);
  const auto& figure = model.nodes[model.scenes[0].nodes[1]];
  EXPECT_EQ(figure.mesh, 0);
  EXPECT_EQ(figure.skin, 0);
  const auto& position = model.accessors[model.meshes[0].primitives[0].attributes.at("POSITION")];
  ASSERT_EQ(position.minValues.size(), 3u);
  const double height = clip.skeleton.restHeight();
  const double extent = *std::max_element(position.maxValues.begin(), position.maxValues.end()) -
                        *std::min_element(position.minValues.begin(), position.minValues.end());
  EXPECT_GT(extent, 0.9 * height);
  EXPECT_LT(extent, 1.5 * height);
}

struct RoundTripCase {
  const char* format;
  bool mesh;
};

class GltfRoundTripTest : public GltfExportTest,
                          public ::testing::WithParamInterface<RoundTripCase> {};

TEST_P(GltfRoundTripTest, AssimpReimportReproducesWorldPositions) {
  for (const Clip& clip : {salsa(300), modern(300)}) {
    const fs::path out = dir_ / (std::string("clip") + GetParam().format);
    exportClip(clip, out, exportOptions([&](ExportOptions& o) { o.mesh = GetParam().mesh; }));
    const Clip back = loadWithAssimp(out);
    EXPECT_NEAR(back.motion.frameTime(), clip.motion.frameTime(), 1e-6);
    const auto gap = worldPositionGap(clip, back);
    EXPECT_LT(gap.worst, 1e-4 * clip.skeleton.restHeight()) << clip.name << ": " << gap.where;
    EXPECT_EQ(back.skeleton.endSites.size(), clip.skeleton.endSites.size());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formats, GltfRoundTripTest,
    ::testing::Values(RoundTripCase{".gltf", false}, RoundTripCase{".glb", false},
                      RoundTripCase{".gltf", true}, RoundTripCase{".glb", true}),
    [](const auto& test) {
      return std::string(test.param.format + 1) + (test.param.mesh ? "_mesh" : "");
    });

TEST_F(GltfExportTest, RoundTripWithRangeRateScaleAndUpAxisMatchesThePreparedClip) {
  const Clip clip = salsa(400);
  const ExportOptions options = exportOptions([](ExportOptions& o) {
    o.range = FrameSpan{100, 340};
    o.framesPerSecond = 30.0;
    o.scale = 0.01;
    o.sourceUp = UpAxis::Z;
  });
  const fs::path out = dir_ / "options.glb";
  const ExportResult result = exportClip(clip, out, options);
  EXPECT_EQ(result.frames, 60);  // 239 source frames at 120 fps span 1.99 s: 60 frames at 30 fps
  const Clip expected = prepareClipForExport(clip, options);
  const Clip back = loadWithAssimp(out);
  EXPECT_NEAR(back.motion.frameTime(), 1.0 / 30.0, 1e-6);
  const auto gap = worldPositionGap(expected, back);
  EXPECT_LT(gap.worst, 1e-4 * expected.skeleton.restHeight()) << gap.where;
}

TEST_F(GltfExportTest, SeparateBufferIsReferencedByFileName) {
  const fs::path out = dir_ / "two files.gltf";
  const ExportResult result = exportClip(salsa(3), out);
  // "<stem>.<16 hex digits of its checksum>.bin", so a new export never overwrites the .bin
  // the old .gltf names (gltf_writer.h).
  ASSERT_EQ(result.files.size(), 2u);
  const std::string bin = result.files[0].filename().string();
  EXPECT_TRUE(std::regex_match(bin, std::regex("two files\\.[0-9a-f]{16}\\.bin"))) << bin;
  ASSERT_TRUE(fs::exists(dir_ / bin));
  const std::string json = readWholeFile(out);
  const std::string uri = "two%20files" + bin.substr(9);
  EXPECT_NE(json.find("\"uri\": \"" + uri + "\""), std::string::npos) << json.substr(0, 400);
  EXPECT_EQ(json.find("base64"), std::string::npos);
  // Exporting another clip over a .gltf replaces the pair: the old .bin is gone, the new one
  // named. (A name without a space: Assimp does not percent-decode the URI when reading.)
  const fs::path pair = dir_ / "pair.gltf";
  const ExportResult first = exportClip(salsa(3), pair);
  const ExportResult again = exportClip(salsa(5), pair);
  EXPECT_NE(again.files[0], first.files[0]);
  EXPECT_FALSE(fs::exists(first.files[0]));
  EXPECT_TRUE(fs::exists(again.files[0]));
  EXPECT_EQ(loadWithAssimp(pair).motion.frameCount(), 5);
}

}  // namespace
}  // namespace chaoreo
