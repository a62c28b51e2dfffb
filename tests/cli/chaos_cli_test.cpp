// chaoreo-cli vary, run as a user would: the BVH it writes, its sidecar, its JSON and its errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/grammar/model_file.h"
#include "core/io/bvh_import.h"
#include "core/io/text_file.h"
#include "core/variation/smoothing_exemplars.h"
#include "core/variation/transition_smoothing.h"
#include "core/variation/variation_generation.h"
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
  EXPECT_EQ(json["placement"], "travel");
  // Each written frame is the source posture named by `order` (BVH keeps 6 decimals); under
  // travel placement its root is turned about the vertical and moved on the floor, its height
  // and tilt kept.
  for (int frame : {0, 100, 400}) {
    const int from = json["order"][frame].get<int>();
    for (int j = 1; j < original.skeleton.jointCount(); ++j) {
      const double dot =
          std::abs(varied.motion.rotation(j, frame).dot(original.motion.rotation(j, from)));
      EXPECT_NEAR(dot, 1.0, 1e-8) << "frame " << frame << " joint " << j;
    }
    const Eigen::Vector3d up = varied.motion.rotation(0, frame) * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d capturedUp = original.motion.rotation(0, from) * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(up.y(), capturedUp.y(), 1e-6) << "frame " << frame;
    EXPECT_NEAR(varied.motion.translations(0)[frame].y(), original.motion.translations(0)[from].y(),
                1e-5)
        << "frame " << frame;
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

// One model per test process (parallel ctest runs the tests of this file side by side).
std::filesystem::path danceModel() {
  static const std::filesystem::path model = [] {
    const auto path = scratchDir() / ("dance-" + std::to_string(::getpid()) + ".model");
    const auto dance = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
    const auto r = runCommand(cli() + " train " + shellQuote(dance.string()) + " -o " +
                              shellQuote(path.string()));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return path;
  }();
  return model;
}

TEST(SmoothCli, FillsEveryJarringTransition) {
  const auto dance = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto model = danceModel();
  const auto varied = scratchDir() / ("to-smooth-" + std::to_string(::getpid()) + ".bvh");
  const auto smoothed = scratchDir() / ("smoothed-" + std::to_string(::getpid()) + ".bvh");
  auto r = runCommand(cli() + " vary " + shellQuote(dance.string()) + " -o " +
                      shellQuote(varied.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto variation = nlohmann::json::parse(r.out);
  EXPECT_EQ(variation["placement"], "travel");
  const int jarring = variation["jarring_count"].get<int>();
  ASSERT_GT(jarring, 0);
  // Insert mode: every jarring seam gets frames of its own, the clip grows by them.
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --transitions jarring --mode insert -o " +
                 shellQuote(smoothed.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["filled"].get<int>(), jarring);
  EXPECT_EQ(json["mode"], "insert");
  EXPECT_EQ(json["fill_method"], "exemplar");  // the default, from the model's training clip
  ASSERT_EQ(json["exemplar_clips"].size(), 1u);
  EXPECT_FALSE(json["exemplar_source_only"].get<bool>());
  int inserted = 0;
  for (const auto& t : json["transitions"]) {
    EXPECT_TRUE(t["jarring"].get<bool>());
    EXPECT_EQ(t["mode"], "insert");
    EXPECT_EQ(t["method"], "exemplar");
    EXPECT_EQ(t["steps_bridged"].get<int>(), 0) << t.dump();
    EXPECT_GT(t["exemplar_joints"].get<int>(), 0) << t.dump();
    EXPECT_GT(t["frames"].get<int>(), 0) << t.dump();
    // At least 1/3 s at the clip's 60 fps, unless the search's own length is longer.
    EXPECT_GE(t["frames"].get<int>(), 20) << t.dump();
    if (t["method"] == "search") {
      EXPECT_EQ(t["steps_observed"].get<int>() + t["steps_bridged"].get<int>(),
                t["frames"].get<int>() + 1)
          << t.dump();
    }
    inserted += t["frames"].get<int>();
  }
  Clip out = loadBvh(smoothed);
  EXPECT_EQ(out.motion.frameCount(), static_cast<int>(variation["order"].size()) + inserted);
  EXPECT_EQ(json["frames"].get<int>(), out.motion.frameCount());

  // Keep-length (the default): the dance keeps its frame count; a seam inside an earlier
  // fill's window is smoothed by that fill and says so.
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --transitions jarring --fill-seconds 0.5 -o " +
                 shellQuote(smoothed.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["mode"], "keep-length");
  EXPECT_EQ(json["filled"].get<int>() + json["covered"].get<int>(), jarring);
  EXPECT_EQ(json["not_filled"].get<int>(), 0);
  std::vector<std::pair<int, int>> windows;  // [begin, end) of each fill
  for (const auto& t : json["transitions"]) {
    if (t["filled"].get<bool>()) {
      EXPECT_EQ(t["frames"].get<int>(), 30) << t.dump();  // 0.5 s at 60 fps
      EXPECT_EQ(t["end"].get<int>() - t["begin"].get<int>(), 30) << t.dump();
      windows.emplace_back(t["begin"].get<int>(), t["end"].get<int>());
    } else {
      EXPECT_THAT(t["problem"].get<std::string>(), HasSubstr("inside the fill of frame"));
      // Covered: its cut lies inside the window of the fill it names, so those frames are new.
      const int index = t["index"].get<int>();
      ASSERT_TRUE(t.contains("covered_by")) << t.dump();
      ASSERT_FALSE(windows.empty()) << t.dump();
      EXPECT_LT(windows.back().first, index) << t.dump();
      EXPECT_LT(index, windows.back().second) << t.dump();
    }
  }
  out = loadBvh(smoothed);
  EXPECT_EQ(out.motion.frameCount(), static_cast<int>(variation["order"].size()));

  // Choosing one transition by its index, with a length of its own, fills just that one; an
  // index that is none, a bad length and a fill over the limit are refused.
  const int first = variation["transitions"][0]["index"].get<int>();
  r = runCommand(cli() + " smooth " + shellQuote(varied.string() + ".variation.json") +
                 " --model " + shellQuote(model.string()) + " --transitions " +
                 std::to_string(first) + ":7 -o " + shellQuote(smoothed.string()) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["filled"], 1);
  EXPECT_EQ(json["transitions"][0]["frames"], 7);
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --transitions 0 -o " +
                 shellQuote(smoothed.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("no abrupt transition at frame 0"));
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --transitions " + std::to_string(first) +
                 ":-3 -o " + shellQuote(smoothed.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("is not a fill length"));
  r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                 shellQuote(model.string()) + " --frames 100000 -o " +
                 shellQuote(smoothed.string()));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_THAT(r.err, HasSubstr("over the limit of 2400 frames"));
}

// The editor's Smooth and chaoreo-cli smooth are one path: for the same transition and mode the
// CLI's BVH holds the frames the editor's project variation plays after accepting the fill.
TEST(SmoothCli, GivesTheEditorsFramesForTheSameTransitionAndMode) {
  const auto dance = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
  const auto model = danceModel();
  const auto varied = scratchDir() / ("same-" + std::to_string(::getpid()) + ".bvh");
  const auto smoothed = scratchDir() / ("same-smoothed-" + std::to_string(::getpid()) + ".bvh");
  auto r = runCommand(cli() + " vary " + shellQuote(dance.string()) + " -o " +
                      shellQuote(varied.string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const VariationRecord record = loadVariationRecord(variationSidecarPath(varied));
  const auto jarring = std::find_if(record.transitions.begin(), record.transitions.end(),
                                    [](const AbruptTransition& t) { return t.jarring; });
  ASSERT_NE(jarring, record.transitions.end());
  const int index = jarring->index;
  const GrammarModel grammar = loadGrammarModel(model);
  const Clip source = loadBvh(record.sourcePath);

  // The editor's exemplar corpus: the open clips the model was trained on (here the source).
  const Clip* open[] = {&source};
  const ExemplarCorpus exemplarCorpus = chooseExemplarCorpus(grammar, open, source);
  ASSERT_FALSE(exemplarCorpus.sourceOnly);
  const auto exemplars = makeExemplarLibrary(grammar, exemplarCorpus);

  for (const auto& [mode, method] : {std::pair{SmoothingMode::KeepLength, FillMethod::Exemplar},
                                     std::pair{SmoothingMode::Insert, FillMethod::Exemplar},
                                     std::pair{SmoothingMode::KeepLength, FillMethod::StatePath},
                                     std::pair{SmoothingMode::Insert, FillMethod::StatePath}}) {
    const std::string modeName =
        std::string(smoothingModeName(mode)) + " " + std::string(fillMethodName(method));
    r = runCommand(cli() + " smooth " + shellQuote(varied.string()) + " --model " +
                   shellQuote(model.string()) + " --transitions " + std::to_string(index) +
                   " --mode " + std::string(smoothingModeName(mode)) + " --fill-method " +
                   std::string(fillMethodName(method)) + " --time-ms 0 --max-expansions 20000 -o " +
                   shellQuote(smoothed.string()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Clip fromCli = loadBvh(smoothed);

    // What the editor does (ui/workflow/workflow_controller.cpp): the project variation played,
    // smoothTransitions on it, the fill accepted with insertFill, the variation played again.
    ProjectVariation v;
    v.order = record.order;
    v.parameters = toVariationParameters(record.settings);
    const Clip played = playVariation(source, v);
    SmoothingOptions options;
    options.mode = mode;
    options.carryFloor = v.parameters.placement == "travel";
    options.rootStepLimit = largestRootStep(source.motion);
    options.search.timeLimitMs = 0;
    options.search.maxExpansions = 20000;
    options.method = method;
    options.exemplars = exemplars;
    auto results = smoothTransitions(grammar, played, {index}, options, {}, {}, v.fills);
    ASSERT_EQ(results.size(), 1u);
    ASSERT_TRUE(results[0].result.has_value()) << results[0].problem;
    EXPECT_EQ(results[0].result->fill.method,
              method == FillMethod::Exemplar ? "exemplar" : "search");
    insertFill(v, results[0].result->fill);
    const Clip fromEditor = playVariation(source, v);

    ASSERT_EQ(fromCli.motion.frameCount(), fromEditor.motion.frameCount()) << modeName;
    double worstAngle = 0.0;
    double worstTranslation = 0.0;
    for (int f = 0; f < fromEditor.motion.frameCount(); ++f) {
      for (int j = 0; j < source.skeleton.jointCount(); ++j) {
        worstAngle = std::max(worstAngle, fromCli.motion.rotation(j, f).angularDistance(
                                              fromEditor.motion.rotation(j, f)));
      }
      worstTranslation = std::max(worstTranslation, (fromCli.motion.translations(0)[f] -
                                                     fromEditor.motion.translations(0)[f])
                                                        .cwiseAbs()
                                                        .maxCoeff());
    }
    // The BVH keeps 6 decimals: the same frames, up to that rounding.
    EXPECT_LT(worstAngle, 1e-5) << modeName;
    EXPECT_LT(worstTranslation, 1e-5) << modeName;
  }
}

}  // namespace
}  // namespace chaoreo
