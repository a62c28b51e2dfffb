#pragma once
// Writes a clip as glTF 2.0: a .gltf JSON file beside a .bin buffer, or one .glb.

#include <filesystem>
#include <string>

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

// The .bin that goes with `gltfPath`: same folder and stem.
std::filesystem::path gltfBinPath(const std::filesystem::path& gltfPath);

// Writes atomically (text_file.h): for Separate, the .bin first and then the .gltf. Throws
// FileError when a file cannot be written, std::invalid_argument for an empty clip.
void saveGltf(const std::filesystem::path& path, const Clip& clip, const GltfWriteOptions& options,
              const Progress& progress = {});

}  // namespace chaoreo
