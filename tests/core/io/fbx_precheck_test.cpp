#include "core/io/fbx_precheck.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "tests/support/nested_fbx.h"

namespace chaoreo {
namespace {

using testing::asciiFbx;
using testing::binaryFbx;
using ::testing::HasSubstr;

std::string errorOf(const std::string& name, const std::string& bytes) {
  try {
    precheckFbxForAssimp(name, bytes);
  } catch (const FileError& e) {
    return e.what();
  }
  return {};
}

TEST(FbxPrecheck, NestingDeeperThanTheLimitIsRefusedWithTheLine) {
  EXPECT_EQ(errorOf("ok.fbx", asciiFbx(kMaxFbxDepth)), "");
  const std::string error = errorOf("deep.fbx", asciiFbx(kMaxFbxDepth + 1));
  // Two lines per scope (its string spans two), after the 3 lines of the header.
  EXPECT_THAT(error, HasSubstr(fmt::format("deep.fbx:{}:", 3 + 2 * kMaxFbxDepth)));
  EXPECT_THAT(error, HasSubstr(fmt::format("nested deeper than {} levels", kMaxFbxDepth)));
  // 1,000,000 scopes overflowed Assimp's stack (a segfault).
  EXPECT_THAT(errorOf("huge.FBX", asciiFbx(1000000)), HasSubstr("nested deeper"));
}

TEST(FbxPrecheck, AnAsciiFbxUnderAnotherNameIsCheckedWhereAssimpWouldReadItAsFbx) {
  // Assimp gives a .gltf that is no glTF to whichever importer's signature matches: FBX's
  // looks for "fbx" in the first 200 bytes.
  EXPECT_THAT(errorOf("deep.gltf", asciiFbx(kMaxFbxDepth + 1)), HasSubstr("nested deeper"));
  EXPECT_THAT(errorOf("deep.gltf", testing::asciiFbxBehindAJsonString(kMaxFbxDepth + 1)),
              HasSubstr("deep.gltf:66: FBX nested deeper"));
  std::string noMention = asciiFbx(kMaxFbxDepth + 1);
  noMention.replace(noMention.find("FBX"), 3, "XYZ");
  EXPECT_EQ(errorOf("deep.gltf", noMention), "");
  EXPECT_THAT(errorOf("deep.fbx", noMention), HasSubstr("nested deeper"));
  // A GLB (by its magic) and a .dae never reach the FBX importer, whatever their heads say:
  // a GLB's binary chunk holds unbalanced braces at random.
  const std::string braces = "FBX2glTF " + std::string(100, '{');
  EXPECT_EQ(errorOf("take.glb", std::string("glTF\x02\0\0\0", 8) + braces), "");
  EXPECT_EQ(errorOf("take.dae", "<?xml FBX COLLADA exporter " + braces), "");
}

TEST(FbxPrecheck, BinaryRecordsNestedTooDeeplyAreRefused) {
  EXPECT_EQ(errorOf("ok.fbx", binaryFbx(kMaxFbxDepth)), "");
  EXPECT_THAT(errorOf("deep.fbx", binaryFbx(kMaxFbxDepth + 1)),
              HasSubstr("deep.fbx: FBX nested deeper than 64 levels (the record at byte"));
  EXPECT_THAT(errorOf("huge.fbx", binaryFbx(200000)), HasSubstr("nested deeper"));
  // By its magic, whatever the name.
  EXPECT_THAT(errorOf("huge.glb", binaryFbx(200000)), HasSubstr("nested deeper"));
  // Truncated or inconsistent offsets are Assimp's to report.
  EXPECT_EQ(errorOf("cut.fbx", binaryFbx(kMaxFbxDepth + 1).substr(0, 100)), "");
}

TEST(FbxPrecheck, AZeroEndOffsetInsideARecordDoesNotHideWhatFollowsIt) {
  // Inside a record Assimp steps over a zero end offset and reads the records after it.
  EXPECT_EQ(errorOf("ok.fbx", binaryFbx(kMaxFbxDepth, true)), "");
  EXPECT_THAT(errorOf("deep.fbx", binaryFbx(200000, true)), HasSubstr("nested deeper"));
}

TEST(FbxPrecheck, AssimpsOwnTestModelsPass) {
  const std::filesystem::path models = "/usr/share/assimp/models/FBX";
  if (!std::filesystem::is_directory(models)) GTEST_SKIP() << "assimp-testmodels not installed";
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(models)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".fbx") continue;
    EXPECT_EQ(errorOf(entry.path().string(), readWholeFile(entry.path())), "") << entry.path();
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

}  // namespace
}  // namespace chaoreo
