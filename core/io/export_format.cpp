#include "core/io/export_format.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "core/util/enum_names.h"

namespace chaoreo {

std::optional<ExportFormat> exportFormatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".bvh") return ExportFormat::Bvh;
  if (ext == ".gltf") return ExportFormat::Gltf;
  if (ext == ".glb") return ExportFormat::Glb;
  return std::nullopt;
}

namespace {
constexpr EnumName<ExportFormat> kFormatNames[] = {
    {ExportFormat::Bvh, "BVH"}, {ExportFormat::Gltf, "glTF"}, {ExportFormat::Glb, "glTF binary"}};
}  // namespace

// Falls back to "?": the name is only shown, never read back.
std::string_view exportFormatName(ExportFormat format) {
  return enumName(kFormatNames, format, "?");
}

std::string_view exportFormatExtension(ExportFormat format) {
  switch (format) {
    case ExportFormat::Bvh:
      return ".bvh";
    case ExportFormat::Gltf:
      return ".gltf";
    case ExportFormat::Glb:
      return ".glb";
  }
  return "";
}

}  // namespace chaoreo
