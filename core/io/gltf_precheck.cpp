#include "core/io/gltf_precheck.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/file_error.h"
#include "core/io/json_document.h"

namespace chaoreo {

namespace {

std::uint32_t readU32(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);  // glTF binary is little-endian, as we are
  return v;
}

// The JSON text of a .glb (its first chunk), or empty when the header is not one. Throws
// FileError for a header or chunk whose declared length runs past the end of the file:
// Assimp allocates what the chunk header says before reading (a 1.9 kB file declaring a
// 1.1 GB JSON chunk took 1.1 GB, and over 10 s under ASan; found by fuzz_gltf_import).
std::string_view glbJson(const std::filesystem::path& path, std::string_view bytes) {
  if (bytes.size() < 12 || bytes.substr(0, 4) != "glTF") return {};
  const std::uint64_t total = readU32(bytes, 8);
  if (total > bytes.size()) {
    throw FileError(
        path.string(), 0,
        fmt::format("binary glTF header says {} bytes, but the file has {}", total, bytes.size()));
  }
  std::size_t at = 12;
  std::string_view json;
  while (at + 8 <= bytes.size()) {
    const std::uint64_t length = readU32(bytes, at);
    if (length > bytes.size() - at - 8) {
      throw FileError(path.string(), 0,
                      fmt::format("binary glTF chunk at byte {} says {} bytes, but only {} follow",
                                  at, length, bytes.size() - at - 8));
    }
    if (at == 12 && bytes.substr(at + 4, 4) == "JSON") json = bytes.substr(at + 8, length);
    at += 8 + length;
  }
  return json;
}

}  // namespace

void precheckGltfForAssimp(const std::filesystem::path& path, std::string_view bytes) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string_view json;
  if (extension == ".glb" || bytes.substr(0, 4) == "glTF") {
    json = glbJson(path, bytes);
  } else if (extension == ".gltf") {
    json = bytes;
  }
  if (json.empty()) return;
  // Assimp parses with recursive rapidjson: 2,000,000 nested brackets overflowed the stack
  // (a crash, issue 15). The JSON kit's bracket scan refuses them, with the line, first;
  // JSON that is only corrupt is left to Assimp, which reports it.
  nlohmann::json document;
  try {
    document = parseJsonDocument(json, path.string(), {.maxDepth = kMaxGltfJsonDepth}, "glTF");
  } catch (const FileError& e) {
    if (std::string_view(e.problem()).find("nested deeper") != std::string_view::npos) throw;
    return;
  }
  if (!document.is_object()) return;
  const auto skins = document.find("skins");
  if (skins == document.end() || !skins->is_array()) return;
  for (std::size_t i = 0; i < skins->size(); ++i) {
    const nlohmann::json& skin = (*skins)[i];
    if (!skin.is_object() || !skin.contains("inverseBindMatrices")) {
      throw FileError(path.string(), 0,
                      fmt::format("skin {} has no inverseBindMatrices; the glTF importer "
                                  "(Assimp 5.2) cannot read such a file (re-export it with "
                                  "inverse bind matrices)",
                                  i));
    }
  }
}

}  // namespace chaoreo
