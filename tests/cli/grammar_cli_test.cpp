// chaoreo-cli train and graph, run as a user would.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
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

TEST_F(GrammarCliTest, TrainRejectsMixedSkeletonsAndGraphRejectsNonModels) {
  const std::string modern =
      chaoreo::testing::corpusFile("cmu-modern-dance-iclone/005_16.bvh").string();
  const CliResult mixed = runCli("train " + salsa("60_10_scaled.bvh") + " " + modern + " -o " +
                                 (dir_ / "x.model").string());
  EXPECT_EQ(mixed.status, 1);
  EXPECT_NE(mixed.out.find("different skeleton"), std::string::npos) << mixed.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.model"));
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

}  // namespace
