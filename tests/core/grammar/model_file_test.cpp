#include "core/grammar/model_file.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/grammar/training_job.h"
#include "core/grammar/vocabulary_file.h"
#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "tests/core/grammar/grammar_test_clips.h"

namespace chaoreo {
namespace {

class ModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("chaoreo_model_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    const Corpus corpus({testing::chainClip("a", 300), testing::chainClip("b", 200, 11.0)});
    model_ = TrainingJob{&corpus, {}, {}}.run().model;
    path_ = dir_ / "model.chaoreo-grammar";
    saveGrammarModel(path_, model_);
    text_ = readWholeFile(path_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void write(const std::string& contents) { writeFileAtomically(path_, contents); }
  std::string loadError() {
    try {
      loadGrammarModel(path_);
    } catch (const FileError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
  std::filesystem::path path_;
  GrammarModel model_;
  std::string text_;
};

TEST_F(ModelFileTest, RoundTripKeepsStatesWeightsAndTables) {
  const GrammarModel loaded = loadGrammarModel(path_);
  ASSERT_EQ(loaded.jointCount(), model_.jointCount());
  for (int j = 0; j < model_.jointCount(); ++j) {
    ASSERT_EQ(loaded.stateCount(j), model_.stateCount(j));
    for (int s = 0; s < model_.stateCount(j); ++s) {
      EXPECT_EQ(loaded.stateRotation(j, s).coeffs(), model_.stateRotation(j, s).coeffs());
    }
    const auto a = model_.graph(j).edges();
    const auto b = loaded.graph(j).edges();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t e = 0; e < a.size(); ++e) {
      EXPECT_EQ(a[e].count, b[e].count);
      EXPECT_DOUBLE_EQ(a[e].weight, b[e].weight);
    }
    if (model_.influence().parentOf(j) >= 0) {
      EXPECT_EQ(loaded.influence().entryCount(j), model_.influence().entryCount(j));
    }
    EXPECT_DOUBLE_EQ(loaded.stats(j).error.p95Deg, model_.stats(j).error.p95Deg);
  }
}

TEST_F(ModelFileTest, RejectsTruncatedFiles) {
  write(text_.substr(0, text_.size() - 100));
  EXPECT_NE(loadError().find("truncated"), std::string::npos) << loadError();
  write(text_.substr(0, 10));
  EXPECT_NE(loadError(), "");
}

TEST_F(ModelFileTest, RejectsCorruptPayloads) {
  std::string corrupt = text_;
  const std::size_t at = corrupt.find("\"states\"") + 12;
  corrupt[at] = corrupt[at] == '1' ? '2' : '1';
  write(corrupt);
  EXPECT_NE(loadError().find("checksum"), std::string::npos) << loadError();
}

TEST_F(ModelFileTest, RejectsOlderAndNewerVersionsAndOtherFiles) {
  const std::string body = text_.substr(text_.find('\n'));
  write("CHAOREO-GRAMMAR 0" + body);
  EXPECT_NE(loadError().find("older"), std::string::npos) << loadError();
  write(fmt::format("CHAOREO-GRAMMAR {}", kGrammarModelFormatVersion + 1) + body);
  EXPECT_NE(loadError().find("newer"), std::string::npos) << loadError();
  write("HIERARCHY\nROOT Hips\n");
  EXPECT_NE(loadError().find("not a Chaoreo grammar model"), std::string::npos) << loadError();
  write("");
  EXPECT_NE(loadError(), "");
}

TEST_F(ModelFileTest, RejectsValidChecksumOverInconsistentContent) {
  // A well-formed file whose transitions name a state the vocabulary lacks.
  std::string payload = text_.substr(text_.find('\n', text_.find('\n') + 1) + 1);
  const std::string from = "\"transitions\":[[0,";
  const std::size_t at = payload.find(from);
  ASSERT_NE(at, std::string::npos);
  payload.replace(at, from.size(), "\"transitions\":[[9999,");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : payload) h = (h ^ c) * 0x100000001b3ULL;
  write(fmt::format("CHAOREO-GRAMMAR 1\nbytes {} fnv1a64 {:016x}\n{}", payload.size(), h, payload));
  EXPECT_NE(loadError().find("9999"), std::string::npos) << loadError();
}

// Version 1 predates the kinematic prior's settings: such a file loads with the prior's
// defaults, the bridges derived from its vocabularies, so it equals a freshly trained model.
TEST_F(ModelFileTest, LoadsVersionOneWithTheDefaultKinematicPrior) {
  ASSERT_EQ(kGrammarModelFormatVersion, 2);
  std::string payload = text_.substr(text_.find('\n', text_.find('\n') + 1) + 1);
  for (const std::string key : {"\"bridge_mass\":", "\"bridge_nearest\":"}) {
    const std::size_t at = payload.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    payload.erase(at, payload.find(',', at) + 1 - at);
  }
  ASSERT_EQ(payload.find("bridge"), std::string::npos);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : payload) h = (h ^ c) * 0x100000001b3ULL;
  write(fmt::format("CHAOREO-GRAMMAR 1\nbytes {} fnv1a64 {:016x}\n{}", payload.size(), h, payload));
  const GrammarModel loaded = loadGrammarModel(path_);
  EXPECT_EQ(loaded.settings().transitions.bridgeMass, TransitionPolicy{}.bridgeMass);
  long long bridges = 0;
  for (int j : model_.modelledJoints()) {
    const auto a = model_.graph(j).edges();
    const auto b = loaded.graph(j).edges();
    ASSERT_EQ(a.size(), b.size()) << j;
    for (std::size_t e = 0; e < a.size(); ++e) {
      EXPECT_EQ(a[e].to, b[e].to);
      EXPECT_EQ(a[e].bridge, b[e].bridge);
      EXPECT_DOUBLE_EQ(a[e].weight, b[e].weight);
    }
    bridges += loaded.graph(j).bridgeCount();
  }
  EXPECT_GT(bridges, 0);
}

TEST_F(ModelFileTest, VocabularyJsonRoundTripsWithLabels) {
  VocabularySet set = vocabulariesOf(model_);
  set["upper"].setLabel(0, "first");
  const auto file = dir_ / "vocabulary.json";
  saveVocabularies(file, set);
  const VocabularySet loaded = loadVocabularies(file);
  ASSERT_EQ(loaded.size(), set.size());
  EXPECT_EQ(loaded.at("upper").label(0), "first");
  EXPECT_EQ(loaded.at("upper").size(), set.at("upper").size());
  writeFileAtomically(file, R"({"format": "chaoreo-vocabulary", "version": 1,
    "joints": {"upper": {"states": [{"q": [0, 0, 0, 0]}]}}})");
  try {
    loadVocabularies(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("upper"), std::string::npos) << e.what();
  }
  writeFileAtomically(file, "{\"format\": \"chaoreo-vocabulary\",\n \"version\": 1,\n oops}");
  try {
    loadVocabularies(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  // A number beyond a double is nlohmann's out_of_range, not parse_error: still a FileError.
  writeFileAtomically(file, R"({"format": "chaoreo-vocabulary", "version": 1e999})");
  EXPECT_THROW(loadVocabularies(file), FileError);
}

}  // namespace
}  // namespace chaoreo
