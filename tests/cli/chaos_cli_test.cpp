// chaoreo-cli vary, run as a user would: the BVH it writes, its sidecar, its JSON and its errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/bvh_import.h"
#include "core/io/text_file.h"
#include "core/variation/variation_record.h"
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

std::filesystem::path scratchDir() {
  const auto dir = std::filesystem::temp_directory_path() / "chaoreo-chaos-cli";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(VaryCli, WritesBvhSidecarAndJson) {
  const auto source = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto out = scratchDir() / "vary.bvh";
  const auto r = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                            shellQuote(out.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const Clip original = loadBvh(source);
  const Clip varied = loadBvh(out);
  ASSERT_EQ(varied.motion.frameCount(), original.motion.frameCount());
  ASSERT_EQ(json["order"].size(), static_cast<std::size_t>(original.motion.frameCount()));
  ASSERT_FALSE(json["transitions"].empty());
  EXPECT_EQ(json["system"]["name"], "rossler");
  EXPECT_EQ(json["system"]["parameters"][0], 0.398);
  // Each written frame is the source posture named by `order` (BVH keeps 6 decimals).
  for (int frame : {0, 100, 400}) {
    const int from = json["order"][frame].get<int>();
    for (int j = 0; j < original.skeleton.jointCount(); ++j) {
      const double dot =
          std::abs(varied.motion.rotation(j, frame).dot(original.motion.rotation(j, from)));
      EXPECT_NEAR(dot, 1.0, 1e-8) << "frame " << frame << " joint " << j;
    }
  }
  // The sidecar holds the same document, readable by the library.
  const VariationRecord record = loadVariationRecord(variationSidecarPath(out));
  EXPECT_EQ(record.order, json["order"].get<std::vector<int>>());
  EXPECT_EQ(record.transitions.size(), json["transitions"].size());
  EXPECT_EQ(record.sourcePath, std::filesystem::absolute(source).lexically_normal().string());
}

TEST(VaryCli, SameArgumentsGiveTheSameFilesAndOptionsApply) {
  const auto source = testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh");
  const auto a = scratchDir() / "a.bvh";
  const auto b = scratchDir() / "b.bvh";
  const std::string options =
      " --system lorenz --perturb=-0.02,0.01,0 --mapping dabby --length 450 --ic 2,1,1 --json";
  const auto ra = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                             shellQuote(a.string()) + options);
  const auto rb = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                             shellQuote(b.string()) + options);
  ASSERT_EQ(ra.exitCode, 0) << ra.err;
  ASSERT_EQ(rb.exitCode, 0) << rb.err;
  EXPECT_EQ(readWholeFile(a), readWholeFile(b));
  const auto json = nlohmann::json::parse(ra.out);
  EXPECT_EQ(json["order"].size(), 450u);
  EXPECT_EQ(json["mapping"], "dabby");
  EXPECT_EQ(json["system"]["parameters"][1], 28.0);
  EXPECT_EQ(json["perturbation"][0], -0.02);
  EXPECT_EQ(json["initial_condition"][0], 2.0);
  EXPECT_EQ(loadBvh(a).motion.frameCount(), 450);
}

TEST(VaryCli, ZeroPerturbationWritesTheSourceOrder) {
  const auto source = testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh");
  const auto out = scratchDir() / "zero.bvh";
  const auto r = runCommand(cli() + " vary " + shellQuote(source.string()) + " -o " +
                            shellQuote(out.string()) + " --perturb 0,0,0 --params classic --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const auto order = json["order"].get<std::vector<int>>();
  for (std::size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], static_cast<int>(i));
  EXPECT_TRUE(json["transitions"].empty());
  EXPECT_EQ(json["system"]["parameters"][2], 5.7);
}

TEST(VaryCli, BadArgumentsFailClearly) {
  const auto source =
      shellQuote(testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh").string());
  const auto out = shellQuote((scratchDir() / "bad.bvh").string());
  auto r = runCommand(cli() + " vary " + source + " -o " + out + " --perturb 1,2");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("--perturb '1,2'"));
  r = runCommand(cli() + " vary " + source + " -o " + out + " --params butterfly");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("bradley-stuart, classic"));
  r = runCommand(cli() + " vary " + source + " -o " + out + " --stride 0");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("--stride: Value 0 not in range 1"));
  r = runCommand(cli() + " vary " + source + " -o " + out +
                 " --params 0.2,0.2,-5 --transient 0 --step 0.05 --stride 100");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("diverged"));
  const auto badBvh = scratchDir() / "broken.bvh";
  writeFileAtomically(badBvh, "HIERARCHY\nROOT a\n{\n  OFFSET 0 x 0\n}\n");
  r = runCommand(cli() + " vary " + shellQuote(badBvh.string()) + " -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr(badBvh.string() + ":4:"));
}

TEST(SmoothCli, FillsEveryJarringTransition) {
  const auto dance = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto model = scratchDir() / "dance.model";
  const auto varied = scratchDir() / "to-smooth.bvh";
  const auto smoothed = scratchDir() / "smoothed.bvh";
  auto r = runCommand(cli() + " train " + shellQuote(dance.string()) + " -o " +
                      shellQuote(model.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runCommand(cli() + " vary " + shellQuote(dance.string()) + " -o " +
                 shellQuote(varied.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto variation = nlohmann::json::parse(r.out);
  const int jarring = variation["jarring_count"].get<int>();
  ASSERT_GT(jarring, 0);
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --transitions jarring -o " +
                 shellQuote(smoothed.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["filled"].get<int>(), jarring);
  int inserted = 0;
  for (const auto& t : json["transitions"]) {
    EXPECT_TRUE(t["jarring"].get<bool>());
    EXPECT_GT(t["frames"].get<int>(), 0) << t.dump();
    inserted += t["frames"].get<int>();
  }
  const Clip out = loadBvh(smoothed);
  EXPECT_EQ(out.motion.frameCount(), static_cast<int>(variation["order"].size()) + inserted);
  EXPECT_EQ(json["frames"].get<int>(), out.motion.frameCount());
  // Choosing one transition by its index fills just that one; an index that is none is refused.
  const int first = variation["transitions"][0]["index"].get<int>();
  r = runCommand(cli() + " smooth " + shellQuote(varied.string() + ".variation.json") +
                 " --model " + shellQuote(model.string()) + " --transitions " +
                 std::to_string(first) + " -o " + shellQuote(smoothed.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["filled"], 1);
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --transitions 0 -o " +
                 shellQuote(smoothed.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("no abrupt transition at frame 0"));
}

}  // namespace
}  // namespace chaoreo
