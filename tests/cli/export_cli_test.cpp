// chaoreo-cli export: the real binary on real clips, and the Khronos validator over every
// shared dance clip when node and the validator are installed (tests/external/gltf).

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"

namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

CommandResult runCommand(const std::string& command) {
  CommandResult run;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("chaoreo_export_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const fs::path input_ = chaoreo::testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
};

TEST_F(ExportCli, ExportsARangeAtAChosenRateAsJson) {
  const CommandResult run =
      runCommand(std::string(CHAOREO_CLI) + " export " + quoted(input_) + " -o " +
                 quoted(dir_ / "out.glb") + " --range 10:69 --fps 30 --scale 0.01 --mesh --json");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  EXPECT_EQ(json["format"], "glTF binary");
  EXPECT_EQ(json["frames"], 30);  // 60 frames at 60 fps span 59/60 s: frames 0..29 at 30 fps
  EXPECT_DOUBLE_EQ(json["fps"].get<double>(), 30.0);
  EXPECT_TRUE(fs::exists(dir_ / "out.glb"));
}

TEST_F(ExportCli, BvhExportRereadsWithTheChosenFramesAndOrder) {
  const CommandResult run =
      runCommand(std::string(CHAOREO_CLI) + " export " + quoted(input_) + " -o " +
                 quoted(dir_ / "out.bvh") + " --range 5:14 --rotation-order ZYX");
  ASSERT_EQ(run.status, 0) << run.output;
  const chaoreo::Clip clip = chaoreo::loadBvh(dir_ / "out.bvh");
  EXPECT_EQ(clip.motion.frameCount(), 10);
  EXPECT_EQ(clip.skeleton.joints[1].channels.size(), 3u);
  EXPECT_EQ(clip.skeleton.joints[1].channels[0], chaoreo::Channel::Zrotation);
}

TEST_F(ExportCli, BadRangeAndUnknownFormatFailWithAMessage) {
  const std::string base = std::string(CHAOREO_CLI) + " export " + quoted(input_) + " -o ";
  const CommandResult range = runCommand(base + quoted(dir_ / "a.glb") + " --range 50:10");
  EXPECT_EQ(range.status, 1);
  EXPECT_NE(range.output.find("range"), std::string::npos) << range.output;
  const CommandResult format = runCommand(base + quoted(dir_ / "a.obj"));
  EXPECT_EQ(format.status, 1);
  EXPECT_NE(format.output.find("a.obj"), std::string::npos) << format.output;
  const CommandResult mesh = runCommand(base + quoted(dir_ / "a.bvh") + " --mesh");
  EXPECT_EQ(mesh.status, 1);
  EXPECT_TRUE(fs::is_empty(dir_));
}

// The done-when check of issue 8, run only where the judge is installed
// (tests/external/gltf/setup.sh); elsewhere it is skipped, saying why.
TEST_F(ExportCli, KhronosValidatorFindsNoErrorInAnyDanceClipExport) {
  const fs::path judge = fs::path(__FILE__).parent_path().parent_path() / "external" / "gltf";
  if (runCommand("command -v node").status != 0) GTEST_SKIP() << "node is not installed";
  if (!fs::exists(judge / "node_modules" / "gltf-validator")) {
    GTEST_SKIP() << "gltf-validator is not installed: run " << (judge / "setup.sh").string();
  }
  const CommandResult run =
      runCommand(quoted(judge / "validate-corpus.sh") + " " + CHAOREO_CLI + " " +
                 quoted(chaoreo::testing::corpusRoot()) + " " + quoted(dir_));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("files valid"), std::string::npos) << run.output;
}

}  // namespace
