// Every loader of untrusted files refuses input over its documented limit (docs/limits.md)
// with a FileError naming the file and the limit, before allocating from the counts.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/grammar/model_file.h"
#include "core/io/assimp_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "core/project/project_file.h"

namespace chaoreo {
namespace {

using ::testing::HasSubstr;

// A two-joint model payload (as saveGrammarModel writes it) with `field` spliced in place of
// the marker, so each test changes one thing.
std::string modelPayload(const std::string& states = "[[1.0,0.0,0.0,0.0]]",
                         const std::string& parent = "0", const std::string& count = "1",
                         const std::string& topology = "[-1,0]") {
  return fmt::format(
      R"({{"joints":[{{"error":{{"max_deg":0.0,"mean_deg":0.0,"p95_deg":0.0,"samples":2}},)"
      R"("influence":[],"modelled":true,"name":"Base","samples":2,)"
      R"("states":[[1.0,0.0,0.0,0.0]],"static":false,"transitions":[[0,0,{}]]}},)"
      R"({{"error":{{"max_deg":0.0,"mean_deg":0.0,"p95_deg":0.0,"samples":2}},)"
      R"("influence":[[0,0,2]],"modelled":true,"name":"End","samples":2,)"
      R"("states":{},"static":false,"transitions":[[0,0,1]]}}],)"
      R"("settings":{{"coverage":0.95,"error_bound_deg":8.0,"max_lloyd_iterations":20,)"
      R"("max_states":4,"seed":1,"self_loop_weight":0.0,"self_loops":"counted",)"
      R"("smoothing":0.0,"source_files":[],"static_threshold_deg":0.5}},)"
      R"("skeleton":{{"end_sites":[{{"joint":1,"offset":[0.0,0.0,30.0]}}],)"
      R"("joints":[{{"channels":["Xposition","Yposition","Zposition","Zrotation","Xrotation",)"
      R"("Yrotation"],"name":"Base","offset":[0.0,0.0,0.0],"parent":-1}},)"
      R"({{"channels":["Zrotation","Xrotation","Yrotation"],"name":"End",)"
      R"("offset":[0.0,0.0,15.0],"parent":{}}}],"position_convention":"additive"}},)"
      R"("topology":{}}})",
      count, states, parent, topology);
}

// FNV-1a 64 as the model file's header line declares it, so the checksum passes and the
// payload checks behind it are what the tests reach (the application's path, not the fuzzer's).
std::string modelFile(const std::string& payload) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : payload) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("CHAOREO-GRAMMAR {}\nbytes {} fnv1a64 {:016x}\n{}", kGrammarModelFormatVersion,
                     payload.size(), h, payload);
}

GrammarModel parseModel(const std::string& text, ChecksumPolicy checksum = ChecksumPolicy::Verify) {
  return parseGrammarModel(std::as_bytes(std::span(text)), "limits.model", checksum);
}

std::string modelError(const std::string& text) {
  try {
    parseModel(text);
  } catch (const FileError& e) {
    return e.what();
  }
  return "(loaded)";
}

// A file of `bytes` bytes that takes no disk space (a hole), to test file-size limits.
std::filesystem::path sparseFile(const std::string& name, std::uintmax_t bytes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     fmt::format("chaoreo-limits-{}-{}", ::getpid(), name);
  writeFileAtomically(path, "x");
  std::filesystem::resize_file(path, bytes);
  return path;
}

TEST(InputLimitsTest, ModelTemplateLoadsSoEachFailureIsTheChangedField) {
  const GrammarModel model = parseModel(modelFile(modelPayload()));
  EXPECT_EQ(model.jointCount(), 2);
}

TEST(InputLimitsTest, ModelChecksumIsVerifiedUnlessTheFuzzerSkipsIt) {
  std::string text = modelFile(modelPayload());
  text.replace(text.find("\"max_states\":4"), 14, "\"max_states\":5");
  EXPECT_THAT(modelError(text), HasSubstr("checksum does not match"));
  EXPECT_EQ(parseModel(text, ChecksumPolicy::Skip).settings().vocabulary.maxStates, 5);
}

TEST(InputLimitsTest, ModelWithTooManyStatesIsRefused) {
  std::string states = "[";
  for (int i = 0; i <= kMaxModelStatesPerJoint; ++i) states += i ? ",[1,0,0,0]" : "[1,0,0,0]";
  states += "]";
  const std::string error = modelError(modelFile(modelPayload(states)));
  EXPECT_THAT(error, HasSubstr("limits.model"));
  EXPECT_THAT(error, HasSubstr(fmt::format("states has {} entries, over the limit of {}",
                                           kMaxModelStatesPerJoint + 1, kMaxModelStatesPerJoint)));
}

TEST(InputLimitsTest, ModelIntegersMustBeIntegersInRange) {
  // nlohmann's get<int>() would convert these unchecked (undefined behaviour for 1e300).
  EXPECT_THAT(modelError(modelFile(modelPayload("[[1,0,0,0]]", "1e300"))),
              HasSubstr("joint parent is not an integer"));
  EXPECT_THAT(modelError(modelFile(modelPayload("[[1,0,0,0]]", "0.5"))),
              HasSubstr("joint parent is not an integer"));
  EXPECT_THAT(modelError(modelFile(modelPayload("[[1,0,0,0]]", "0", "18446744073709551615"))),
              HasSubstr("transition count is over"));
  EXPECT_THAT(modelError(modelFile(modelPayload("[[1,0,0,0]]", "0", "-3"))),
              HasSubstr("transition count = -3 is outside"));
  EXPECT_THAT(modelError(modelFile(modelPayload("[[1,0,0,0]]", "0", "1", "[-1,4294967296]"))),
              HasSubstr("topology parent is over 2147483647"));
  EXPECT_THAT(modelError(modelFile(modelPayload("[[1,0,0,0]]", "-4294967296"))),
              HasSubstr("joint parent = -4294967296 is outside"));
}

TEST(InputLimitsTest, DeeplyNestedModelJsonIsRefusedWhileParsing) {
  const std::string deep = std::string(10'000, '[') + std::string(10'000, ']');
  EXPECT_THAT(modelError(modelFile(modelPayload(deep))),
              HasSubstr(fmt::format("nested deeper than {} levels", kMaxModelJsonDepth)));
}

TEST(InputLimitsTest, OversizedModelFileIsRefusedBeforeReading) {
  const auto path = sparseFile("big.model", kMaxGrammarModelBytes + 1);
  try {
    loadGrammarModel(path);
    ADD_FAILURE() << "loaded";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("over the limit"));
  }
  std::filesystem::remove(path);
}

std::string projectError(const std::string& text) {
  try {
    parseProject(text, {}, "limits.chaoreo");
  } catch (const FileError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(InputLimitsTest, ProjectWithTooManyClipsIsRefusedBeforeReadingThem) {
  std::string clips = "[0";
  for (std::size_t i = 0; i < kMaxProjectClips; ++i) clips += ",0";
  clips += "]";
  const std::string error =
      projectError(R"({"format": "chaoreo-project", "version": 1, "clips": )" + clips + "}");
  EXPECT_THAT(error, HasSubstr("limits.chaoreo"));
  EXPECT_THAT(error, HasSubstr(fmt::format("clips has {} entries, over the limit of {}",
                                           kMaxProjectClips + 1, kMaxProjectClips)));
}

TEST(InputLimitsTest, DeeplyNestedProjectJsonIsRefusedWhileParsing) {
  // Would load (the editor object is free-form) and then overflow the stack when saved.
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  EXPECT_THAT(projectError(R"({"format": "chaoreo-project", "editor": )" + deep + "}"),
              HasSubstr(fmt::format("nested deeper than {} levels", kMaxProjectJsonDepth)));
}

TEST(InputLimitsTest, ProjectNumberBeyondADoubleIsAFileError) {
  // Found by fuzz_project_file: the JSON parser throws out_of_range, not parse_error, here.
  EXPECT_THAT(projectError(R"({"format": "chaoreo-project", "version": 1e999})"),
              HasSubstr("number overflow"));
}

TEST(InputLimitsTest, OversizedProjectFileIsRefusedBeforeReading) {
  const auto path = sparseFile("big.chaoreo", kMaxProjectBytes + 1);
  EXPECT_THROW(
      {
        try {
          loadProject(path);
        } catch (const FileError& e) {
          EXPECT_THAT(e.what(), HasSubstr("over the limit"));
          throw;
        }
      },
      FileError);
  std::filesystem::remove(path);
}

TEST(InputLimitsTest, BvhFramesAreBoundedByJointsTimesFrames) {
  // 9,999 joints and one channel: each row is 2 bytes, but the clip would hold 9,999
  // quaternions per row, so the rows allowed are kMaxBvhJointFrames / 9,999.
  constexpr int kJoints = kMaxBvhJoints - 1;
  const long long maxRows = kMaxBvhJointFrames / kJoints;
  std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int j = 1; j < kJoints; ++j) {
    text += fmt::format("JOINT j{}\n{{\nOFFSET 0 0 0\nEnd Site\n{{\nOFFSET 0 0 1\n}}\n}}\n", j);
  }
  text += fmt::format("}}\nMOTION\nFrames: {}\nFrame Time: 0.01\n", maxRows + 1);
  for (long long f = 0; f <= maxRows; ++f) text += "0\n";
  try {
    parseBvh(text, "wide.bvh");
    ADD_FAILURE() << "parsed";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("wide.bvh"));
    EXPECT_THAT(e.what(), HasSubstr(fmt::format("more than {} frames", maxRows)));
  }
}

TEST(InputLimitsTest, OversizedFileIsRefusedBeforeAssimpReadsIt) {
  const auto path = sparseFile("big.fbx", kMaxInputFileBytes + 1);
  try {
    loadWithAssimp(path);
    ADD_FAILURE() << "loaded";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("over the limit"));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace chaoreo
