// chaoreo-cli info and fk, run as a user would.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/corpus.h"
#include "tests/support/run_command.h"

namespace chaoreo {
namespace {

using ::testing::HasSubstr;
using testing::runCommand;
using testing::shellQuote;

std::string cli() { return shellQuote(CHAOREO_CLI); }

TEST(InfoCli, JsonDescribesFile) {
  const auto path = testing::corpusFile("parser-cases/131_03.bvh");
  const auto r = runCommand(cli() + " info --json " + shellQuote(path.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(info["joints"], 31);
  EXPECT_EQ(info["frames"], 1102);
  EXPECT_NEAR(info["frame_time"].get<double>(), 0.0083333, 1e-9);
  EXPECT_EQ(info["joint_list"][0]["rotation_order"], "ZYX");
  EXPECT_TRUE(info["conventions_agree"].get<bool>());
}

TEST(InfoCli, WarnsOnFrameCountMismatch) {
  const auto path = testing::corpusFile("parser-cases/Boxing_Toes.bvh");
  const auto r = runCommand(cli() + " info --json " + shellQuote(path.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("Frames: 3069"));
  EXPECT_EQ(nlohmann::json::parse(r.out)["files"][0]["frames"], 3070);
}

TEST(InfoCli, ReportsConventionAndHonoursOverride) {
  const auto path = testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh");
  auto r = runCommand(cli() + " info --json " + shellQuote(path.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["files"][0]["position_convention"], "additive");
  r = runCommand(cli() + " info --json --positions replace " + shellQuote(path.string()));
  EXPECT_EQ(nlohmann::json::parse(r.out)["files"][0]["position_convention"], "replace");
}

TEST(InfoCli, BadFileFailsWithLineOnStderr) {
  const auto bad = std::filesystem::temp_directory_path() / "chaoreo-bad-info.bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT a\n{\n  OFFSET 0 x 0\n}\n";
  const auto r = runCommand(cli() + " info " + shellQuote(bad.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr(bad.string() + ":4:"));
  EXPECT_THAT(r.err, HasSubstr("found 'x'"));
  std::filesystem::remove(bad);
}

TEST(FkCli, PositionsOfJointsAndEndSites) {
  const auto path = testing::corpusFile("parser-cases/test_simple.bvh");
  const auto r = runCommand(cli() + " fk --json --frame 0 " + shellQuote(path.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto fk = nlohmann::json::parse(r.out);
  ASSERT_EQ(fk["joints"].size(), 2u);
  EXPECT_EQ(fk["joints"][1]["name"], "End");
  EXPECT_NEAR(fk["joints"][1]["position"][2].get<double>(), 15.0, 1e-9);
  EXPECT_EQ(fk["end_sites"][0]["name"], "End_End");
  EXPECT_NEAR(fk["end_sites"][0]["position"][2].get<double>(), 45.0, 1e-9);
}

TEST(FkCli, FrameOutOfRangeIsAnError) {
  const auto path = testing::corpusFile("parser-cases/test_simple.bvh");
  const auto r = runCommand(cli() + " fk --frame 7 " + shellQuote(path.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("frame 7 is out of range"));
}

}  // namespace
}  // namespace chaoreo
