#include "core/project/clip_relocation.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/project/project_file.h"
#include "tests/core/project/project_test_data.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::sampleProject;
using testing::touchFile;

class ClipRelocationTest : public testing::ProjectFolderTest {
 protected:
  ClipRelocationTest() : ProjectFolderTest("relocate-", "old") {}
};

TEST_F(ClipRelocationTest, PresentClipsAreNotMissing) {
  EXPECT_TRUE(missingClips(sampleProject(folder_ / "old")).empty());
}

TEST_F(ClipRelocationTest, MovedClipsAreListedAndOneLocationFindsTheOthers) {
  // The project lives elsewhere, so the relative paths do not follow the move.
  const fs::path projectFile = folder_ / "projects" / "dance.chaoreo";
  fs::create_directories(projectFile.parent_path());
  saveProject(projectFile, sampleProject(folder_ / "old"));
  fs::rename(folder_ / "old", folder_ / "new");

  Project project = loadProject(projectFile);
  const std::vector<MissingClip> missing = missingClips(project);
  ASSERT_EQ(missing.size(), 2u);
  EXPECT_EQ(missing[0].clip, 0);
  EXPECT_EQ(missing[0].path, folder_ / "old" / "a.bvh");
  EXPECT_EQ(missing[1].path, folder_ / "old" / "b.bvh");

  const std::vector<int> relocated = relocateClip(project, 0, folder_ / "new" / "a.bvh");
  EXPECT_EQ(relocated, (std::vector<int>{0, 1}));
  EXPECT_TRUE(missingClips(project).empty());
  EXPECT_EQ(project.clips[1].path, folder_ / "new" / "b.bvh");
}

TEST_F(ClipRelocationTest, SiblingsNotInTheNewFolderStayMissing) {
  Project project = sampleProject(folder_ / "old");
  fs::remove_all(folder_ / "old");
  touchFile(folder_ / "elsewhere" / "renamed.bvh");
  EXPECT_EQ(relocateClip(project, 0, folder_ / "elsewhere" / "renamed.bvh"), std::vector<int>{0});
  const auto missing = missingClips(project);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].clip, 1);
}

TEST_F(ClipRelocationTest, RelocatingToANonFileIsRefused) {
  Project project = sampleProject(folder_ / "old");
  EXPECT_THROW(relocateClip(project, 0, folder_ / "nope.bvh"), std::invalid_argument);
  EXPECT_THROW(relocateClip(project, 0, folder_), std::invalid_argument);
  EXPECT_THROW(relocateClip(project, 7, folder_ / "old" / "a.bvh"), std::out_of_range);
  EXPECT_EQ(project.clips[0].path, folder_ / "old" / "a.bvh");
}

TEST_F(ClipRelocationTest, MismatchNamesTheDifference) {
  ProjectClip expected{"salsa", "/x/a.bvh", true, 100, 3, 0.0, {}, {}, {}};
  Clip clip;
  clip.sourcePath = "/y/a.bvh";
  clip.skeleton.joints.resize(3);
  clip.motion = Motion(clip.skeleton, 100, 1.0 / 30);
  EXPECT_FALSE(relocatedClipMismatch(expected, clip).has_value());
  clip.motion = Motion(clip.skeleton, 99, 1.0 / 30);
  const auto problem = relocatedClipMismatch(expected, clip);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("99 frames"), std::string::npos) << *problem;
}

}  // namespace
}  // namespace chaoreo
