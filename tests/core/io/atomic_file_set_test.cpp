// Multi-file writes (core/io/atomic_file_set.h): a failure at any point leaves the old set as
// it was; the output lock serialises writers.

#include "core/io/atomic_file_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "core/io/file_error.h"
#include "core/io/json_document.h"
#include "core/io/output_lock.h"
#include "core/io/same_file.h"
#include "core/io/text_file.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class AtomicFileSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("chaoreo-file-set-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

TEST_F(AtomicFileSetTest, WritesEveryFile) {
  const PendingFile files[] = {{dir_ / "a.bin", "AAA"}, {dir_ / "a.gltf", "GGG"}};
  writeFileSetAtomically(files);
  EXPECT_EQ(readWholeFile(dir_ / "a.bin"), "AAA");
  EXPECT_EQ(readWholeFile(dir_ / "a.gltf"), "GGG");
  EXPECT_EQ(names(), (std::vector<std::string>{"a.bin", "a.gltf"}));
}

TEST_F(AtomicFileSetTest, AFailedRenameRollsBackTheFilesAlreadyReplaced) {
  writeFileAtomically(dir_ / "v.bvh", "old bvh");
  fs::create_directories(dir_ / "v.json" / "full");  // a rename over it fails
  const PendingFile files[] = {{dir_ / "v.bvh", "new bvh"}, {dir_ / "v.json", "new json"}};
  try {
    writeFileSetAtomically(files);
    FAIL() << "the rename over a folder succeeded";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), (dir_ / "v.json").string());
    EXPECT_THAT(e.problem(), HasSubstr("rename failed"));
  }
  EXPECT_EQ(readWholeFile(dir_ / "v.bvh"), "old bvh");
  EXPECT_EQ(names(), (std::vector<std::string>{"v.bvh", "v.json"})) << "no temporary, no backup";
  // A file that did not exist before is removed again.
  fs::remove(dir_ / "v.bvh");
  EXPECT_THROW(writeFileSetAtomically(files), FileError);
  EXPECT_FALSE(fs::exists(dir_ / "v.bvh"));
}

TEST_F(AtomicFileSetTest, AWriteThatFailsLeavesTheOldSetAndNoTemporaries) {
  writeFileAtomically(dir_ / "a.bin", "old bin");
  writeFileAtomically(dir_ / "a.gltf", "old gltf");
  // RLIMIT_FSIZE stands for a full disk: write() fails with EFBIG (SIGXFSZ ignored). In a
  // child, so that the limit does not outlive the test.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string big(100'000, 'x');
    const PendingFile files[] = {{dir_ / "a.bin", big}, {dir_ / "a.gltf", "new gltf"}};
    try {
      writeFileSetAtomically(files);
    } catch (const FileError& e) {
      ::_exit(e.problem().find("write failed") != std::string::npos ? 3 : 4);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << "the write did not fail as on a full disk";
  EXPECT_EQ(readWholeFile(dir_ / "a.bin"), "old bin");
  EXPECT_EQ(readWholeFile(dir_ / "a.gltf"), "old gltf");
  EXPECT_EQ(names(), (std::vector<std::string>{"a.bin", "a.gltf"}));
}

TEST_F(AtomicFileSetTest, TheOutputLockSerialisesWriters) {
  const fs::path out = dir_ / "p.gltf";
  std::atomic<int> inside{0};
  std::atomic<int> most{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 20; ++i) {
        const OutputLock lock(out);
        most = std::max(most.load(), ++inside);
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --inside;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(most.load(), 1);
  EXPECT_TRUE(fs::exists(OutputLock::lockPathFor(out)));
  EXPECT_EQ(OutputLock::lockPathFor(out).filename(), ".p.gltf.lock");
}

TEST_F(AtomicFileSetTest, SameFileIsByDeviceAndInode) {
  writeFileAtomically(dir_ / "a.bvh", "x");
  fs::create_hard_link(dir_ / "a.bvh", dir_ / "b.bvh");
  fs::create_symlink(dir_ / "a.bvh", dir_ / "c.bvh");
  writeFileAtomically(dir_ / "d.bvh", "x");
  EXPECT_TRUE(isSameFile(dir_ / "a.bvh", dir_ / "." / "a.bvh"));
  EXPECT_TRUE(isSameFile(dir_ / "a.bvh", dir_ / "b.bvh"));
  EXPECT_TRUE(isSameFile(dir_ / "a.bvh", dir_ / "c.bvh"));
  EXPECT_FALSE(isSameFile(dir_ / "a.bvh", dir_ / "d.bvh"));
  EXPECT_FALSE(isSameFile(dir_ / "a.bvh", dir_ / "missing.bvh"));
}

TEST_F(AtomicFileSetTest, AZeroSizeFileWithContentsIsRead) {
  if (!fs::exists("/proc/self/status")) GTEST_SKIP();
  EXPECT_EQ(fs::file_size("/proc/self/status"), 0u);
  EXPECT_THAT(readWholeFile("/proc/self/status"), HasSubstr("Pid:"));
}

// The JSON kit: every loader's errors have the line where the text goes wrong.
TEST(JsonDocumentTest, ErrorsNameTheLine) {
  const JsonLimits limits{.maxBytes = 1000, .maxDepth = 3};
  const auto problemAt = [&](const std::string& text) -> std::pair<int, std::string> {
    try {
      parseJsonDocument(text, "f.json", limits, "thing");
    } catch (const FileError& e) {
      return {e.line(), e.problem()};
    }
    return {-1, "loaded"};
  };
  EXPECT_EQ(problemAt("{\n\"a\": 1,\n@\n}").first, 3);
  EXPECT_THAT(problemAt("{\n\"a\": 1,\n@\n}").second, HasSubstr("corrupt JSON"));
  EXPECT_THAT(problemAt("{\n\"a\": [1,\n").second,
              HasSubstr("truncated: the JSON ends before the thing does"));
  const auto deep = problemAt("{\n\"a\": [\n[\n[1]]]}");
  EXPECT_EQ(deep.first, 4);
  EXPECT_THAT(deep.second, HasSubstr("nested deeper than 3 levels"));
  EXPECT_EQ(problemAt("{\"a\": \"[[[[[[\"}").second, "loaded")
      << "brackets in strings do not count";
  const auto huge = problemAt("{\n\"a\":\n1e999}");
  EXPECT_EQ(huge.first, 3);
  EXPECT_THAT(huge.second, HasSubstr("corrupt JSON"));
  EXPECT_THAT(problemAt(std::string(1001, ' ')).second, HasSubstr("over the limit of 1000"));
  // The model payload starts on line 3.
  try {
    parseJsonDocument("{\n@}", "m.model", limits, "model", 3);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 4);
  }
}

}  // namespace
}  // namespace chaoreo
