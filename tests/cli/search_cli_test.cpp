// chaoreo-cli interpolate and eval-inbetween, run as a user would, on small corpus files.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/corpus.h"
#include "tests/support/run_command.h"

namespace chaoreo {
namespace {

using ::testing::HasSubstr;
using testing::runCommand;
using testing::shellQuote;

std::string cli() {
  return shellQuote(CHAOREO_CLI);
}

class InterpolateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    clip_ = testing::corpusFile("parser-cases/test_mocapbank_lf.bvh").string();
    // ctest runs each test in its own process, in parallel: the model is per process, or one
    // test's TearDownTestSuite deletes it while another test still reads it.
    model_ = (std::filesystem::temp_directory_path() /
              ("chaoreo-search-cli-" + std::to_string(::getpid()) + ".model"))
                 .string();
    const auto r = runCommand(cli() + " train " + shellQuote(clip_) + " -o " + shellQuote(model_));
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  static void TearDownTestSuite() { std::filesystem::remove(model_); }
  static std::string clip_;
  static std::string model_;
};
std::string InterpolateCli::clip_;
std::string InterpolateCli::model_;

TEST_F(InterpolateCli, FillsAGapAndWritesTheRequestedFrames) {
  const auto out = std::filesystem::temp_directory_path() / "chaoreo-interpolate.bvh";
  const auto r = runCommand(cli() + " interpolate --model " + shellQuote(model_) + " --from " +
                            shellQuote(clip_ + ":20") + " --to " + shellQuote(clip_ + ":300") +
                            " --frames 30 --max-nodes 5000 --json -o " + shellQuote(out.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["reached_goal"].get<bool>()) << j["reason"];
  EXPECT_TRUE(j["relaxed_influence"].is_boolean()) << j.dump();
  EXPECT_EQ(j["frames"], 30);
  EXPECT_LE(j["peak_nodes"].get<int>(), 5000);
  EXPECT_GT(j["expansions"].get<long>(), 0);
  EXPECT_GE(j["ms"].get<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(j["cost"].get<double>()));
  const auto info = runCommand(cli() + " info --json " + shellQuote(out.string()));
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["files"][0]["frames"], 32);  // both ends + 30
  std::filesystem::remove(out);
}

TEST_F(InterpolateCli, ABadFrameReferenceIsAClearError) {
  const auto out = std::filesystem::temp_directory_path() / "chaoreo-interpolate-bad.bvh";
  auto r = runCommand(cli() + " interpolate --model " + shellQuote(model_) + " --from " +
                      shellQuote(clip_) + " --to " + shellQuote(clip_ + ":3") + " -o " +
                      shellQuote(out.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("FILE:FRAME"));
  r = runCommand(cli() + " interpolate --model " + shellQuote(model_) + " --from " +
                 shellQuote(clip_ + ":2") + " --to " + shellQuote(clip_ + ":9999") + " -o " +
                 shellQuote(out.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("out of range"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(EvalInbetweenCli, PrintsAllThreeMethodsPerLength) {
  const std::string train = testing::corpusFile("parser-cases/test_mocapbank_lf.bvh").string();
  const std::string test = testing::corpusFile("parser-cases/131_03.bvh").string();
  // Different skeletons: a clear error, not a table.
  auto r = runCommand(cli() + " eval-inbetween --train " + shellQuote(train) + " --test " +
                      shellQuote(test) + " --lengths 5");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("skeleton"));

  const std::string same = testing::corpusFile("parser-cases/test_mocapbank_crlf.bvh").string();
  r = runCommand(cli() + " eval-inbetween --train " + shellQuote(train) + " --test " +
                 shellQuote(same) + " --lengths 5,15 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out)["rows"];
  // Five rows per length: zero-velocity, interpolation, interpolation+seams, chaoreo (the
  // exemplar fill) and chaoreo-state-path (issue 4's fill of the searched state path).
  ASSERT_EQ(rows.size(), 10u);
  std::map<std::pair<std::string, int>, nlohmann::json> byKey;
  const auto l2q = [&](const char* method, int length) {
    return byKey[std::make_pair(std::string(method), length)]["l2q"].get<double>();
  };
  for (const auto& row : rows) {
    byKey[std::make_pair(row["method"].get<std::string>(), row["length"].get<int>())] = row;
    EXPECT_GT(row["windows"].get<int>(), 0);
    for (const char* metric : {"l2q", "l2p", "npss", "foot_skate", "seam_velocity_jump", "jerk",
                               "nearest_training_deg"}) {
      EXPECT_TRUE(std::isfinite(row[metric].get<double>())) << metric;
      EXPECT_GE(row[metric].get<double>(), 0.0) << metric;
    }
    for (const char* metric :
         {"foot_skate", "seam_velocity_jump", "jerk", "nearest_training_deg"}) {
      ASSERT_TRUE(row["truth"].contains(metric)) << metric;
      EXPECT_TRUE(std::isfinite(row["truth"][metric].get<double>())) << metric;
    }
  }
  ASSERT_EQ(byKey.size(), 10u);
  // On real motion, standing still is worse than interpolating, and worse for longer gaps.
  EXPECT_GT(l2q("zero-velocity", 15), l2q("interpolation", 15));
  EXPECT_GT(l2q("zero-velocity", 15), l2q("zero-velocity", 5));
  // What a dancer sees: a frozen body has planted feet that never slide, and jolts at both
  // seams more than a blend does.
  const auto metric = [&](const char* method, int length, const char* name) {
    return byKey[std::make_pair(std::string(method), length)][name].get<double>();
  };
  EXPECT_EQ(metric("zero-velocity", 15, "foot_skate"), 0.0);
  EXPECT_GT(metric("zero-velocity", 15, "seam_velocity_jump"),
            metric("interpolation", 15, "seam_velocity_jump"));
  const auto& interpolation = byKey[std::make_pair(std::string("interpolation"), 5)];
  EXPECT_EQ(interpolation["complete"], interpolation["windows"]);
}

}  // namespace
}  // namespace chaoreo
