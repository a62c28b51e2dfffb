// Fuzz target for the glTF importer (Assimp, then core/io/assimp_import.cpp's skeleton and
// sampling): any .gltf or .glb must either load or throw FileError — never crash, hang, or
// allocate by an unchecked count. Assimp reads files, so each input is written to a
// temporary file first (.glb when it starts with the binary magic "glTF", else .gltf; the
// seeds embed their buffers as data: URIs). What loads is also written as BVH.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/io/assimp_import.h"
#include "core/io/bvh_writer.h"
#include "core/io/file_error.h"
#include "core/io/finite_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bool binary = bytes.substr(0, 4) == "glTF";
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("chaoreo-fuzz-" + std::to_string(::getpid()) + (binary ? ".glb" : ".gltf"));
  if (std::FILE* out = std::fopen(file.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), out);
    std::fclose(out);
  } else {
    return 0;
  }
  try {
    const chaoreo::Clip clip = chaoreo::loadWithAssimp(file);
    try {
      chaoreo::requireFiniteClip(clip);
      chaoreo::formatBvh(chaoreo::bvhFromClip(clip));
    } catch (const std::invalid_argument&) {
      // Non-finite values are refused before writing (finite_check.h), as the CLI does.
    }
  } catch (const chaoreo::FileError&) {
  }
  std::filesystem::remove(file);
  return 0;
}
