#include "core/io/gltf_precheck.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

#include "core/io/file_error.h"

namespace chaoreo {
namespace {

using ::testing::HasSubstr;

void appendU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A binary glTF: header, one JSON chunk (padded to 4 bytes), then `tail` as it is.
std::string glb(std::string json, const std::string& tail = {},
                std::optional<std::uint32_t> declaredJson = {}) {
  while (json.size() % 4) json.push_back(' ');
  std::string out = "glTF";
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + tail.size()));
  appendU32(out, declaredJson.value_or(static_cast<std::uint32_t>(json.size())));
  out += "JSON" + json + tail;
  return out;
}

std::string errorOf(const std::string& name, const std::string& bytes) {
  try {
    precheckGltfForAssimp(name, bytes);
  } catch (const FileError& e) {
    return e.what();
  }
  return {};
}

TEST(GltfPrecheck, ASkinWithoutInverseBindMatricesIsRefusedNotHandedToAssimp) {
  // Assimp 5.2 dereferenced a null pointer on this (fuzz_gltf_import; regressions/gltf_import).
  const std::string json = R"({"asset":{"version":"2.0"},"skins":[{"joints":[0]}]})";
  EXPECT_THAT(errorOf("a.glb", glb(json)), HasSubstr("skin 0 has no inverseBindMatrices"));
  EXPECT_THAT(errorOf("a.gltf", json), HasSubstr("a.gltf"));
  EXPECT_THAT(errorOf("a.GLTF", json), HasSubstr("inverseBindMatrices"));
}

TEST(GltfPrecheck, DeeplyNestedJsonIsRefusedBeforeAssimpsRecursiveParser) {
  // 2,000,000 nested arrays overflowed Assimp's stack (a segfault in `chaoreo-cli info`).
  const std::string deep = R"({"asset":{"version":"2.0"},"extras":)" + std::string(2000000, '[') +
                           std::string(2000000, ']') + "}";
  for (const std::string& name : {std::string("d.gltf"), std::string("d.glb")}) {
    const std::string error = errorOf(name, name.ends_with(".glb") ? glb(deep) : deep);
    EXPECT_THAT(error, HasSubstr(name)) << name;
    EXPECT_THAT(error, HasSubstr(fmt::format("nested deeper than {} levels", kMaxGltfJsonDepth)))
        << name;
  }
  // As deep as allowed, and corrupt JSON, are Assimp's to judge.
  const std::string allowed = R"({"asset":{"version":"2.0"},"extras":)" +
                              std::string(kMaxGltfJsonDepth - 2, '[') +
                              std::string(kMaxGltfJsonDepth - 2, ']') + "}";
  EXPECT_EQ(errorOf("ok.gltf", allowed), "");
  EXPECT_EQ(errorOf("bad.gltf", R"({"asset": @})"), "");
}

TEST(GltfPrecheck, AChunkLongerThanTheFileIsRefused) {
  // A 1.9 kB file declaring a 1.1 GB JSON chunk made Assimp allocate 1.1 GB.
  const std::string json = R"({"asset":{"version":"2.0"}})";
  EXPECT_THAT(errorOf("b.glb", glb(json, {}, 1140851864u)),
              HasSubstr("chunk at byte 12 says 1140851864 bytes"));
  std::string binChunk;
  appendU32(binChunk, 4000000000u);
  binChunk += "BIN";
  binChunk.push_back('\0');
  EXPECT_THAT(errorOf("b.glb", glb(json, binChunk)), HasSubstr("says 4000000000 bytes"));
  std::string shortFile = glb(json);
  shortFile.resize(shortFile.size() - 4);  // the header's total now runs past the end
  EXPECT_THAT(errorOf("b.glb", shortFile), HasSubstr("header says"));
}

TEST(GltfPrecheck, WellFormedFilesAndOtherFormatsPass) {
  const std::string json =
      R"({"asset":{"version":"2.0"},"skins":[{"joints":[0],"inverseBindMatrices":3}]})";
  EXPECT_EQ(errorOf("c.glb", glb(json)), "");
  EXPECT_EQ(errorOf("c.gltf", json), "");
  EXPECT_EQ(errorOf("c.gltf", "not json at all"), "") << "left to Assimp, which reports it";
  EXPECT_EQ(errorOf("c.fbx", json), "") << "only glTF is checked";
}

}  // namespace
}  // namespace chaoreo
