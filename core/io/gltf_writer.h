#pragma once
// Writes a clip as glTF 2.0: a .gltf JSON file beside a .bin buffer, or one .glb.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/motion/motion.h"
#include "core/util/progress.h"

namespace chaoreo {

enum class GltfContainer {
  Separate,  // .gltf text that refers to a .bin file
  Binary,    // .glb
};

struct GltfWriteOptions {
  GltfContainer container = GltfContainer::Binary;
  bool mesh = false;  // add a capsule-per-bone figure skinned to the joints
};

// The bytes of an export before anything touches the disk.
struct GltfBytes {
  std::string main;    // the .gltf JSON, or the whole .glb
  std::string bin;     // the .bin buffer (Separate only)
  std::string binUri;  // the .bin's file name as the .gltf refers to it (Separate only)
};

// `binUri` names the .bin for a Separate container (ignored for Binary).
GltfBytes formatGltf(const Clip& clip, const GltfWriteOptions& options,
                     const std::string& binUri = "", const Progress& progress = {});

// The .bin that goes with `gltfPath` and holds `bin`: same folder, "<stem>.<checksum>.bin"
// (16 hex digits of FNV-1a 64 of the bytes). A new export never overwrites the .bin the old
// .gltf refers to, so the pair on disk always matches (docs/export.md, "Files").
std::filesystem::path gltfBinPath(const std::filesystem::path& gltfPath, std::string_view bin);

// Writes atomically as a set (atomic_file_set.h) under the output's lock (output_lock.h): for
// Separate, the new .bin under its own name, then the .gltf renamed over the old one, and only
// then the .bin the old .gltf referred to is deleted (when it was one of ours: "<stem>.bin" or
// "<stem>.<checksum>.bin"). Returns the files written, the .gltf last. Throws FileError when a
// file cannot be written (the old pair is left whole), std::invalid_argument for an empty clip
// or a number that is not finite.
std::vector<std::filesystem::path> saveGltf(const std::filesystem::path& path, const Clip& clip,
                                            const GltfWriteOptions& options,
                                            const Progress& progress = {});

}  // namespace chaoreo
