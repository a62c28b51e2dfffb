// SIGKILL in the middle of saving or autosaving must never leave a corrupt or lost project:
// a child process saves two different versions in a loop, the test kills it with SIGKILL at
// random moments, and after each kill the file on disk must load and be one of the two.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include "core/project/autosave.h"
#include "core/project/project_file.h"
#include "tests/core/project/project_test_data.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::sampleProject;

enum class Writer { Save, Autosave };

// Kills a saving child `kills` times; returns how many kills found each version on disk.
std::pair<int, int> killWhileSaving(Writer writer, const fs::path& folder, int kills) {
  const fs::path projectPath = folder / "dance.chaoreo";
  // Large enough (about 0.5 MB) that a kill often lands inside a write.
  const Project versionA = sampleProject(folder / "clips", 1, 60, 40);
  const Project versionB = sampleProject(folder / "clips", 2, 120, 40);
  const fs::path watched = writer == Writer::Save ? projectPath : autosavePathBeside(projectPath);
  auto write = [&](const Project& p) {
    if (writer == Writer::Save) {
      saveProject(projectPath, p);
    } else {
      writeAutosave(p, projectPath);
    }
  };
  write(versionA);

  std::mt19937 random(12345);
  std::uniform_int_distribution<int> delayUs(0, 40000);
  int sawA = 0;
  int sawB = 0;
  for (int k = 0; k < kills; ++k) {
    const pid_t child = ::fork();
    if (child == 0) {
      for (int i = 0;; ++i) write(i % 2 == 0 ? versionB : versionA);
    }
    EXPECT_GT(child, 0);
    std::this_thread::sleep_for(std::chrono::microseconds(2000 + delayUs(random)));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);

    const Project onDisk =
        writer == Writer::Save ? loadProject(watched) : readAutosave(watched).project;
    const int frames = onDisk.variations.at(0).fills.at(0).frameCount();
    EXPECT_TRUE(frames == 60 || frames == 120) << "kill " << k;
    // The whole document is one of the two versions, not a mix.
    const Project& expected = frames == 60 ? versionA : versionB;
    EXPECT_EQ(projectToJson(onDisk, folder), projectToJson(expected, folder)) << "kill " << k;
    (frames == 60 ? sawA : sawB) += 1;
  }
  std::printf("%d kills: old/new version on disk %d/%d times\n", kills, sawA, sawB);
  return {sawA, sawB};
}

class SaveKillTest : public testing::ProjectFolderTest {
 protected:
  SaveKillTest() : ProjectFolderTest("kill-") {}
};

TEST_F(SaveKillTest, KilledSaveLeavesTheOldOrTheNewProject) {
  const auto [sawA, sawB] = killWhileSaving(Writer::Save, folder_, 12);
  EXPECT_EQ(sawA + sawB, 12);
  // The temporaries the killed saves left are cleaned up by the next save.
  saveProject(folder_ / "dance.chaoreo", sampleProject(folder_ / "clips"));
  for (const auto& entry : fs::directory_iterator(folder_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST_F(SaveKillTest, KilledAutosaveLeavesTheOldOrTheNewAutosave) {
  const auto [sawA, sawB] = killWhileSaving(Writer::Autosave, folder_, 12);
  EXPECT_EQ(sawA + sawB, 12);
  // The project file was never written by the autosaves.
  EXPECT_FALSE(fs::exists(folder_ / "dance.chaoreo"));
}

}  // namespace
}  // namespace chaoreo
