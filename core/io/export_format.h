#pragma once
// The file formats a clip can be exported to, chosen by the output file's extension.

#include <filesystem>
#include <optional>
#include <string_view>

namespace chaoreo {

enum class ExportFormat {
  Bvh,   // .bvh text
  Gltf,  // .gltf JSON beside a .bin buffer of the same stem
  Glb,   // .glb: JSON and buffer in one binary container
};

// The format for `path`'s extension (case-insensitive), or nullopt when none fits.
std::optional<ExportFormat> exportFormatForPath(const std::filesystem::path& path);

// "BVH", "glTF", "glTF binary": for messages and the export dialog.
std::string_view exportFormatName(ExportFormat format);

// ".bvh", ".gltf", ".glb".
std::string_view exportFormatExtension(ExportFormat format);

}  // namespace chaoreo
