#include "core/variation/variation_record.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/bvh_import.h"
#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

VariationRecord sampleRecord() {
  const Clip clip = loadBvh(testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh"));
  VariationRecord r;
  r.sourcePath = clip.sourcePath;
  r.sourceFrames = clip.motion.frameCount();
  r.frameTime = clip.motion.frameTime();
  r.settings.system = rosslerClassic();
  r.settings.perturbation = {0.125, -0.3, 1e-7};
  r.settings.mapping = CellMapping::Dabby;
  r.settings.length = 400;
  const Variation v = makeVariation(clip, r.settings);
  r.order = v.order;
  r.transitions = v.transitions;
  return r;
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("chaoreo_variation_record_" + name);
}

TEST(VariationRecord, RoundTripsEveryField) {
  const VariationRecord r = sampleRecord();
  ASSERT_FALSE(r.transitions.empty());
  const auto path = scratch("roundtrip.json");
  saveVariationRecord(path, r);
  const VariationRecord back = loadVariationRecord(path);
  EXPECT_EQ(back.sourcePath, r.sourcePath);
  EXPECT_EQ(back.sourceFrames, r.sourceFrames);
  EXPECT_EQ(back.frameTime, r.frameTime);
  EXPECT_EQ(back.settings.system.parameters, r.settings.system.parameters);
  EXPECT_EQ(back.settings.perturbation, r.settings.perturbation);  // bit for bit
  EXPECT_EQ(back.settings.mapping, CellMapping::Dabby);
  EXPECT_EQ(back.order, r.order);
  ASSERT_EQ(back.transitions.size(), r.transitions.size());
  for (std::size_t i = 0; i < r.transitions.size(); ++i) {
    EXPECT_EQ(back.transitions[i].index, r.transitions[i].index);
    EXPECT_EQ(back.transitions[i].difference.score, r.transitions[i].difference.score);
    EXPECT_EQ(back.transitions[i].jarring, r.transitions[i].jarring);
  }
  // The stored parameters regenerate the stored order.
  EXPECT_EQ(variationOrder(back.sourceFrames, back.settings).order, back.order);
  std::filesystem::remove(path);
}

TEST(VariationRecord, BadFilesNameTheProblem) {
  const auto path = scratch("bad.json");
  writeFileAtomically(path, "{\n  \"format\": \"chaoreo-variation\",\n  oops\n}\n");
  try {
    loadVariationRecord(path);
    FAIL() << "malformed JSON was accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  nlohmann::json j = variationToJson(sampleRecord());
  const auto expectProblem = [&](const nlohmann::json& doc, const std::string& words) {
    writeFileAtomically(path, doc.dump());
    try {
      loadVariationRecord(path);
      ADD_FAILURE() << "accepted a file that should fail with " << words;
    } catch (const FileError& e) {
      EXPECT_NE(e.problem().find(words), std::string::npos) << e.what();
    }
  };
  nlohmann::json noOrder = j;
  noOrder.erase("order");
  expectProblem(noOrder, "\"order\"");
  nlohmann::json outOfRange = j;
  outOfRange["order"][3] = j["source"]["frames"];
  expectProblem(outOfRange, "order[3]");
  nlohmann::json wrongTransition = j;
  wrongTransition["transitions"][0]["to"] = -7;
  expectProblem(wrongTransition, "transitions[0]");
  nlohmann::json badMapping = j;
  badMapping["mapping"] = "voronoi";
  expectProblem(badMapping, "mapping");
  nlohmann::json future = j;
  future["version"] = 99;
  expectProblem(future, "version 99");
  // A number beyond a double is nlohmann's out_of_range, not parse_error.
  writeFileAtomically(path, R"({"format": "chaoreo-variation", "version": 1e999})");
  EXPECT_THROW(loadVariationRecord(path), FileError);
  std::filesystem::remove(path);
  EXPECT_THROW(loadVariationRecord(scratch("missing.json")), FileError);
}

TEST(VariationRecord, SidecarSitsBesideTheBvh) {
  EXPECT_EQ(variationSidecarPath("out/dance.bvh"),
            std::filesystem::path("out/dance.bvh.variation.json"));
}

}  // namespace
}  // namespace chaoreo
