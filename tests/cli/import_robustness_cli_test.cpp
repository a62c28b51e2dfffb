// Files that are not what a command expects, run through the real chaoreo-cli (issue 15's
// "every error clear", issue 18's cut file): FBX nested deep enough to overflow Assimp's
// recursive parsers, a clip of another format given to a BVH-only command, and a BVH cut inside
// its motion block. Each fails on the build before the fix (CHAOREO_CLI_UNDER_TEST, as in
// robustness_cli_test.cpp; docs/robustness.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/text_file.h"
#include "tests/support/bounded_cli.h"
#include "tests/support/corpus.h"
#include "tests/support/guarded_run.h"
#include "tests/support/nested_fbx.h"
#include "tests/support/run_command.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::shellQuote;

// Bounded: tests/support/bounded_cli.h.
CommandResult cli(const std::string& arguments) {
  return testing::runBoundedCli(arguments);
}

std::string q(const fs::path& p) {
  return shellQuote(p.string());
}

class ImportRobustnessCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("chaoreo-import-robustness-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) {
    writeFileAtomically(dir_ / name, bytes);
    return dir_ / name;
  }

  fs::path dir_;
  const fs::path simple_ = testing::corpusFile("parser-cases/test_simple.bvh");
};

TEST_F(ImportRobustnessCli, ADeeplyNestedFbxIsAnErrorNotACrash) {
  // Each overflowed the stack of Assimp's recursive FBX parser (exit 139) before the precheck:
  // ASCII, binary (its nesting behind a zero end offset that Assimp steps over), and an ASCII
  // FBX named .gltf, which Assimp hands to its FBX importer once the glTF ones decline it (its
  // braces behind what the glTF precheck's JSON scan takes for a string).
  const fs::path ascii = write("deep.fbx", testing::asciiFbx(1000000));
  const fs::path binary = write("deepb.fbx", testing::binaryFbx(200000, true));
  const fs::path renamed = write("fbx.gltf", testing::asciiFbxBehindAJsonString(1000000));
  for (const fs::path& deep : {ascii, binary, renamed}) {
    for (const std::string& command :
         {"info " + q(deep), "export " + q(deep) + " -o " + q(dir_ / "d.bvh")}) {
      const CommandResult r = cli(command);
      EXPECT_EQ(r.exitCode, 1) << command << ": " << r.err;
      EXPECT_THAT(r.err, HasSubstr(deep.string())) << command;
      EXPECT_THAT(r.err, HasSubstr("FBX nested deeper than 64 levels")) << command;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "d.bvh"));
}

TEST_F(ImportRobustnessCli, ABvhOnlyCommandGivenAnotherFormatSaysSo) {
  const fs::path glb = dir_ / "take.glb";
  ASSERT_EQ(cli("export " + q(simple_) + " -o " + q(glb)).exitCode, 0);
  // The clip by its extension: which command reads only BVH, and how to convert.
  for (const std::string& command :
       {"fk " + q(glb) + " --frame 0", "vary " + q(glb) + " -o " + q(dir_ / "v.bvh"),
        "train " + q(glb) + " -o " + q(dir_ / "m.model")}) {
    const CommandResult r = cli(command);
    EXPECT_EQ(r.exitCode, 1) << command << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(glb.string() + ": a glb clip; "));
    EXPECT_THAT(r.err, HasSubstr("reads BVH files only: convert it first with `chaoreo-cli "
                                 "export " +
                                 glb.string() + " -o " + (dir_ / "take.bvh").string() + "`"))
        << command;
    EXPECT_THAT(r.err, Not(HasSubstr("NUL byte"))) << command;
  }
  // By its bytes, whatever the name: a GLB named .bvh, an image given to info.
  const fs::path named = dir_ / "take.bvh";
  fs::copy_file(glb, named);
  CommandResult r = cli("fk " + q(named) + " --frame 0");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err,
              HasSubstr(named.string() + ": this is a binary glTF (GLB) file, not a BVH file"));
  const fs::path png = write("photo.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  r = cli("info " + q(png));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(png.string() + ": this is a PNG image, not a BVH file"));
}

// test_simple.bvh (2 joints, 9 channels) declaring 6 frames, cut inside the 5th.
std::string cutBvh() {
  std::string text = readWholeFile(testing::corpusFile("parser-cases/test_simple.bvh"));
  const std::size_t motion = text.find("Frames:");
  text = text.substr(0, motion) + "Frames: 6\nFrame Time: 0.033333\n";
  for (int f = 0; f < 4; ++f) text += "0 1 2 3 4 5 6 7 8\n";
  return text + "0 1 2 3";
}

TEST_F(ImportRobustnessCli, ACutBvhIsDescribedByInfoWithAWarningAndRefusedElsewhere) {
  const std::string text = cutBvh();
  const fs::path cut = write("cut.bvh", text);
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  const std::string where = cut.string() + ":" + std::to_string(lines) + ": ";
  CommandResult r = cli("info --json " + q(cut));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: " + where +
                               "the motion block is cut short: the file ends inside frame 5 (4 "
                               "of its 9 values); kept the 4 complete frames of 6 declared"));
  EXPECT_EQ(nlohmann::json::parse(r.out)["files"][0]["frames"], 4);
  // Commands that make something from the clip refuse it, saying how much is whole.
  r = cli("fk " + q(cut) + " --frame 0");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(where + "the motion block is cut short"));
  EXPECT_THAT(r.err, HasSubstr("4 complete frames of 6 declared"));
}

}  // namespace
}  // namespace chaoreo
