// chaoreo-cli train and graph, run as a user would.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/corpus.h"

namespace {

struct CliResult {
  int status = 0;
  std::string out;
};

CliResult runCli(const std::string& arguments) {
  const std::string command = std::string(CHAOREO_CLI) + " " + arguments + " 2>&1";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::array<char, 4096> buffer{};
  while (const std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) {
    result.out.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class GrammarCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("chaoreo_grammar_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string salsa(const std::string& name) {
    return chaoreo::testing::corpusFile("cmu-salsa-beemsoft/" + name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(GrammarCliTest, TrainPrintsPerJointFiguresAndGraphExportsThem) {
  const std::string model = (dir_ / "salsa.model").string();
  const CliResult train =
      runCli("train " + salsa("60_10_scaled.bvh") + " " + salsa("61_10_scaled.bvh") + " -o " +
             model + " --error-deg 10 --seed 3 --json");
  ASSERT_EQ(train.status, 0) << train.out;
  const auto report = nlohmann::json::parse(train.out);
  ASSERT_GT(report["joints"].size(), 10u);
  for (const auto& j : report["joints"]) {
    if (!j["modelled"].get<bool>()) continue;
    EXPECT_LE(j["states"].get<int>(), 400);
    if (!j["static"].get<bool>()) {
      EXPECT_LE(j["p95_error_deg"].get<double>(), 10.0) << j.dump();
    }
  }
  EXPECT_GT(report["totals"]["edges"].get<long long>(), 0);
  EXPECT_GT(report["seconds"].get<double>(), 0.0);
  long long bridges = 0;
  for (const auto& j : report["joints"]) {
    if (j["modelled"].get<bool>()) bridges += j["bridges"].get<long long>();
  }
  EXPECT_GT(bridges, 0);  // the kinematic prior is on by default (docs/grammar.md)
  // --bridge-mass 0 gives the seed's graphs: no bridges, fewer edges.
  const CliResult plain =
      runCli("train " + salsa("60_10_scaled.bvh") + " -o " + (dir_ / "plain.model").string() +
             " --error-deg 10 --seed 3 --bridge-mass 0 --json");
  ASSERT_EQ(plain.status, 0) << plain.out;
  // Kept in a variable: a range-for over a member of a temporary reads freed memory (ASan).
  const nlohmann::json plainDoc = nlohmann::json::parse(plain.out);
  for (const auto& j : plainDoc["joints"]) {
    if (j["modelled"].get<bool>()) {
      EXPECT_EQ(j["bridges"].get<long long>(), 0) << j.dump();
    }
  }

  const std::string joint = report["joints"][0]["name"].get<std::string>();
  const CliResult dot = runCli("graph " + model + " --joint " + joint + " --format dot");
  ASSERT_EQ(dot.status, 0) << dot.out;
  EXPECT_EQ(dot.out.rfind("digraph", 0), 0u) << dot.out.substr(0, 200);
  EXPECT_NE(dot.out.find("->"), std::string::npos);
  const CliResult json = runCli("graph " + model + " --joint " + joint + " --format json");
  ASSERT_EQ(json.status, 0) << json.out;
  const auto graph = nlohmann::json::parse(json.out);
  EXPECT_EQ(graph["states"].size(), report["joints"][0]["states"].get<std::size_t>());
  EXPECT_EQ(graph["edges"].size(), report["joints"][0]["edges"].get<std::size_t>());
  const CliResult missing = runCli("graph " + model + " --joint NoSuchJoint");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("NoSuchJoint"), std::string::npos) << missing.out;
}

TEST_F(GrammarCliTest, TrainLeavesOutOtherSkeletonsListsThemAndGraphRejectsNonModels) {
  const std::string modern =
      chaoreo::testing::corpusFile("cmu-modern-dance-iclone/005_16.bvh").string();
  // Clips of another skeleton than the first readable one are left out and listed (a
  // library mixes takes); the model is the first skeleton's.
  const CliResult mixed = runCli("train " + salsa("60_10_scaled.bvh") + " " + modern + " -o " +
                                 (dir_ / "x.model").string() + " --max-states 40");
  EXPECT_EQ(mixed.status, 0) << mixed.out;
  EXPECT_NE(mixed.out.find("skipped (another skeleton): " + modern + ": "), std::string::npos)
      << mixed.out;
  EXPECT_NE(mixed.out.find("trained on 1 clips; 1 of another skeleton"), std::string::npos)
      << mixed.out;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "x.model"));
  // Nothing of the first skeleton left to train on is an error that lists every problem.
  const std::string notBvh = (dir_ / "x.model").string();
  std::filesystem::copy_file(notBvh, dir_ / "m.bvh");
  const CliResult none =
      runCli("train " + (dir_ / "m.bvh").string() + " -o " + (dir_ / "y.model").string());
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.out.find("no clip to train on"), std::string::npos) << none.out;
  EXPECT_NE(none.out.find((dir_ / "m.bvh").string() + ":1: "), std::string::npos) << none.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "y.model"));
  const CliResult bogus = runCli("graph " + modern + " --joint Hips");
  EXPECT_EQ(bogus.status, 1);
  EXPECT_NE(bogus.out.find("not a Chaoreo grammar model"), std::string::npos) << bogus.out;
  // More states than a model file may hold: refused before training, nothing written.
  const CliResult huge = runCli("train " + salsa("60_10_scaled.bvh") + " -o " +
                                (dir_ / "huge.model").string() + " --max-states 100001");
  EXPECT_NE(huge.status, 0);
  EXPECT_NE(huge.out.find("--max-states"), std::string::npos) << huge.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "huge.model"));
}

// A library: folders (their subfolders with --recursive), read clip by clip; in a log a
// progress line per pass, JSON saying what was sampled and skipped.
TEST_F(GrammarCliTest, TrainReadsFoldersRecursivelyAndReportsProgressLines) {
  std::filesystem::create_directories(dir_ / "lib" / "couple");
  std::filesystem::copy_file(salsa("60_10_scaled.bvh"), dir_ / "lib" / "60_10.bvh");
  std::filesystem::copy_file(salsa("61_10_scaled.bvh"), dir_ / "lib" / "couple" / "61_10.bvh");
  std::ofstream(dir_ / "lib" / "couple" / "broken.bvh") << "HIERARCHY\nROOT\n";
  const std::string lib = (dir_ / "lib").string();
  const CliResult flat = runCli("train " + lib + " -o " + (dir_ / "flat.model").string() +
                                " --max-states 40 --json --progress none");
  ASSERT_EQ(flat.status, 0) << flat.out;
  EXPECT_EQ(nlohmann::json::parse(flat.out)["totals"]["clips"].get<int>(), 1);
  const CliResult deep =
      runCli("train " + lib + " --recursive -o " + (dir_ / "deep.model").string() +
             " --max-states 40 --sample-frames 1000 --progress lines");
  ASSERT_EQ(deep.status, 0) << deep.out;
  EXPECT_NE(deep.out.find("100% sampling 3/3 clips"), std::string::npos) << deep.out;
  EXPECT_NE(deep.out.find("100% counting 2/2 clips"), std::string::npos) << deep.out;
  EXPECT_NE(deep.out.find(
                "skipped (unreadable): " + (dir_ / "lib" / "couple" / "broken.bvh").string() + ":"),
            std::string::npos)
      << deep.out;
  EXPECT_NE(deep.out.find("total: 2 clips"), std::string::npos) << deep.out;
  const CliResult empty = runCli("train " + (dir_ / "lib" / "couple").string() + " -o " +
                                 (dir_ / "e.model").string() + " --progress none");
  EXPECT_EQ(empty.status, 0) << empty.out;  // 61_10 and the broken file
  std::filesystem::create_directories(dir_ / "nothing");
  const CliResult nothing =
      runCli("train " + (dir_ / "nothing").string() + " -o " + (dir_ / "n.model").string());
  EXPECT_EQ(nothing.status, 1);
  EXPECT_NE(nothing.out.find("no .bvh files in the folder"), std::string::npos) << nothing.out;
}

}  // namespace
