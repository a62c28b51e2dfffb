#include "core/io/assimp_import.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/clip_loader.h"
#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "core/motion/forward_kinematics.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

// Assimp's own test models (Debian package assimp-testmodels, in scripts/install-deps.sh).
const fs::path kAssimpModels = "/usr/share/assimp/models";

TEST(AssimpImportTest, ReadsTheSkeletalAnimationOfAnFbxFile) {
  const Clip clip = loadClip(kAssimpModels / "FBX/animation_with_skeleton.fbx");
  EXPECT_GT(clip.skeleton.jointCount(), 1);
  EXPECT_GT(clip.motion.frameCount(), 1);
  EXPECT_GT(clip.skeleton.restHeight(), 0.0);
  for (int j = 1; j < clip.skeleton.jointCount(); ++j) EXPECT_LT(clip.skeleton.joints[j].parent, j);
  // The animation moves something: some joint's world position changes between first and last
  // frame.
  const auto first = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 0));
  const auto last = forwardKinematics(
      clip.skeleton, clip.motion.posture(clip.skeleton, clip.motion.frameCount() - 1));
  double moved = 0.0;
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    moved = std::max(moved, (first.jointPositions[j] - last.jointPositions[j]).norm());
  }
  EXPECT_GT(moved, 1e-3 * clip.skeleton.restHeight());
}

TEST(AssimpImportTest, ReadsTheSkeletalAnimationOfAColladaFile) {
  const Clip clip = loadClip(kAssimpModels / "Collada/anims_with_full_rotations_between_keys.DAE");
  EXPECT_GT(clip.skeleton.jointCount(), 10);
  // Keys 3 s apart are sampled at 30 fps.
  EXPECT_NEAR(clip.motion.frameTime(), 1.0 / 30.0, 1e-9);
  EXPECT_GT(clip.motion.frameCount(), 60);
}

TEST(AssimpImportTest, FileWithoutAnimationIsAClearError) {
  for (const char* model : {"FBX/box.fbx", "Collada/duck.dae"}) {
    try {
      loadClip(kAssimpModels / model);
      ADD_FAILURE() << model << " loaded";
    } catch (const FileError& e) {
      EXPECT_NE(e.problem().find("no skeletal animation"), std::string::npos) << e.what();
      EXPECT_NE(e.path().find(model), std::string::npos);
    }
  }
}

TEST(AssimpImportTest, MissingUnreadableAndUnsupportedFilesAreFileErrors) {
  const fs::path dir = fs::temp_directory_path() / "chaoreo_assimp_import_test";
  fs::create_directories(dir);
  writeFileAtomically(dir / "broken.gltf", "{ \"asset\": ");
  writeFileAtomically(dir / "clip.xyz", "nothing");
  EXPECT_THROW(loadClip(dir / "absent.glb"), FileError);
  EXPECT_THROW(loadClip(dir / "broken.gltf"), FileError);
  EXPECT_THROW(loadClip(dir / "clip.xyz"), FileError);
  fs::remove_all(dir);
}

TEST(ClipLoaderTest, PicksTheReaderByExtension) {
  EXPECT_TRUE(isLoadableClip("a.BVH"));
  EXPECT_TRUE(isLoadableClip("a.glb"));
  EXPECT_FALSE(isLoadableClip("a.obj"));
  const Clip bvh = loadClip(testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh"));
  EXPECT_EQ(bvh.skeleton.joints[0].name, "hip");
}

}  // namespace
}  // namespace chaoreo
