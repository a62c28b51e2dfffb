#include "core/project/autosave.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "core/project/project_file.h"
#include "tests/core/project/project_test_data.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::sampleProject;

class AutosaveTest : public testing::ProjectFolderTest {
 protected:
  AutosaveTest() : ProjectFolderTest("autosave-") {}
  void SetUp() override {
    ProjectFolderTest::SetUp();
    const char* old = std::getenv("XDG_STATE_HOME");
    oldState_ = old ? std::optional<std::string>(old) : std::nullopt;
    ::setenv("XDG_STATE_HOME", (folder_ / "state").c_str(), 1);
    projectPath_ = folder_ / "work" / "dance.chaoreo";
    fs::create_directories(projectPath_.parent_path());
  }
  void TearDown() override {
    if (oldState_) {
      ::setenv("XDG_STATE_HOME", oldState_->c_str(), 1);
    } else {
      ::unsetenv("XDG_STATE_HOME");
    }
    fs::permissions(projectPath_.parent_path(), fs::perms::owner_all, fs::perm_options::add);
    ProjectFolderTest::TearDown();
  }
  // Makes `path` look older than now so that a following write is strictly newer.
  static void age(const fs::path& path) {
    fs::last_write_time(path, fs::last_write_time(path) - std::chrono::seconds(10));
  }

  fs::path projectPath_;
  std::optional<std::string> oldState_;
};

TEST_F(AutosaveTest, AutosaveSitsBesideTheProjectAsAHiddenFile) {
  EXPECT_EQ(autosavePathBeside(projectPath_), folder_ / "work" / ".dance.chaoreo.autosave");
  EXPECT_EQ(perUserAutosaveFolder(), folder_ / "state" / "chaoreo" / "autosave");
  const fs::path written = writeAutosave(sampleProject(folder_ / "clips"), projectPath_);
  EXPECT_EQ(written, autosavePathBeside(projectPath_));
}

TEST_F(AutosaveTest, NewerAutosaveIsOfferedAndLoadsTheUnsavedWork) {
  saveProject(projectPath_, sampleProject(folder_ / "clips", 1));
  age(projectPath_);
  writeAutosave(sampleProject(folder_ / "clips", 2), projectPath_);
  const auto recovery = findRecovery(projectPath_);
  ASSERT_TRUE(recovery.has_value());
  EXPECT_EQ(recovery->projectPath, fs::absolute(projectPath_));
  EXPECT_EQ(recovery->project.view.currentFrame, 19);  // revision 2, not the saved revision 1
  EXPECT_EQ(recovery->project.clips[0].path, folder_ / "clips" / "a.bvh");
  EXPECT_THAT(recovery->reason, ::testing::HasSubstr("newer"));
}

TEST_F(AutosaveTest, OlderAutosaveIsNotOffered) {
  writeAutosave(sampleProject(folder_ / "clips", 2), projectPath_);
  age(autosavePathBeside(projectPath_));
  saveProject(projectPath_, sampleProject(folder_ / "clips", 3));
  EXPECT_FALSE(findRecovery(projectPath_).has_value());
}

TEST_F(AutosaveTest, AutosaveOfAProjectWhoseFileIsGoneIsOffered) {
  writeAutosave(sampleProject(folder_ / "clips", 2), projectPath_);
  const auto recovery = findRecovery(projectPath_);
  ASSERT_TRUE(recovery.has_value());
  EXPECT_THAT(recovery->reason, ::testing::HasSubstr("gone"));
}

TEST_F(AutosaveTest, CorruptAutosaveIsNotOffered) {
  saveProject(projectPath_, sampleProject(folder_ / "clips", 1));
  age(projectPath_);
  writeFileAtomically(autosavePathBeside(projectPath_), "{\"format\": \"chaoreo-proj");
  EXPECT_FALSE(findRecovery(projectPath_).has_value());
  EXPECT_THROW(readAutosave(autosavePathBeside(projectPath_)), FileError);
  // A number beyond a double is nlohmann's out_of_range, not parse_error.
  writeFileAtomically(autosavePathBeside(projectPath_), R"({"autosave": {"savedAt": 1e999}})");
  EXPECT_FALSE(findRecovery(projectPath_).has_value());
  EXPECT_THROW(readAutosave(autosavePathBeside(projectPath_)), FileError);
}

// The autosave reader applies the project reader's limits (json_document.h): before, a
// free-form "editor" object nested 100 deep loaded from an autosave that the project reader
// refuses, and a corrupt autosave's error had no line.
TEST_F(AutosaveTest, AutosaveIsReadWithTheProjectsLimitsAndLineNumbers) {
  const fs::path written = writeAutosave(sampleProject(folder_ / "clips", 1), projectPath_);
  nlohmann::json document = nlohmann::json::parse(readWholeFile(written));
  nlohmann::json deep = nlohmann::json::array();
  for (int i = 0; i < 100; ++i) deep = nlohmann::json::array({deep});
  document["view"]["editor"]["deep"] = deep;
  writeFileAtomically(written, document.dump(1));
  try {
    readAutosave(written);
    FAIL() << "an autosave nested 100 deep loaded";
  } catch (const FileError& e) {
    EXPECT_THAT(e.problem(), ::testing::HasSubstr(fmt::format("nested deeper than {} levels",
                                                              kMaxProjectJsonDepth)));
    EXPECT_GT(e.line(), 1);
  }
  std::string text =
      readWholeFile(writeAutosave(sampleProject(folder_ / "clips", 1), projectPath_));
  const std::size_t at = text.find("\"clips\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "@@");
  writeFileAtomically(written, text);
  try {
    readAutosave(written);
    FAIL() << "a corrupt autosave loaded";
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n')));
    EXPECT_THAT(e.problem(), ::testing::HasSubstr("corrupt JSON"));
  }
}

TEST_F(AutosaveTest, DiscardRemovesTheAutosave) {
  writeAutosave(sampleProject(folder_ / "clips"), projectPath_);
  discardAutosave(projectPath_);
  EXPECT_FALSE(fs::exists(autosavePathBeside(projectPath_)));
  EXPECT_FALSE(findRecovery(projectPath_).has_value());
}

TEST_F(AutosaveTest, ReadOnlyProjectFolderAutosavesToThePerUserFolder) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  saveProject(projectPath_, sampleProject(folder_ / "clips", 1));
  age(projectPath_);
  fs::permissions(projectPath_.parent_path(), fs::perms::owner_write, fs::perm_options::remove);
  const fs::path written = writeAutosave(sampleProject(folder_ / "clips", 4), projectPath_);
  EXPECT_EQ(written.parent_path(), perUserAutosaveFolder());
  const auto recovery = findRecovery(projectPath_);
  ASSERT_TRUE(recovery.has_value());
  EXPECT_EQ(recovery->project.view.currentFrame, 21);
}

TEST_F(AutosaveTest, UntitledAutosaveOfACrashedEditorIsAnOrphan) {
  // A child process autosaves an untitled session and dies without cleaning up.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      writeAutosave(sampleProject(folder_ / "clips", 5), {});
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // This process's own untitled autosave is alive, so it is not an orphan.
  writeAutosave(sampleProject(folder_ / "clips", 6), {});

  const std::vector<RecoveryCandidate> orphans = findOrphanedAutosaves();
  ASSERT_EQ(orphans.size(), 1u);
  EXPECT_TRUE(orphans[0].projectPath.empty());
  EXPECT_EQ(orphans[0].project.view.currentFrame, 22);
  EXPECT_THAT(orphans[0].autosavePath.filename().string(),
              ::testing::HasSubstr("untitled-" + std::to_string(child)));
  discardAutosave({});
  EXPECT_FALSE(fs::exists(untitledAutosavePath()));
}

}  // namespace
}  // namespace chaoreo
