#include "core/io/clip_loader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

#include "core/io/assimp_import.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/cut_motion_error.h"
#include "core/io/file_error.h"

namespace chaoreo {

namespace {

constexpr std::array<std::string_view, 5> kExtensions{".bvh", ".gltf", ".glb", ".fbx", ".dae"};

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::span<const std::string_view> loadableClipExtensions() {
  return kExtensions;
}

bool isLoadableClip(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

Clip loadClip(const std::filesystem::path& path, const ClipLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    // Before the extension: a folder or a typo is reported as such, not as a file type.
    throw FileError(path.string(), 0,
                    std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  }
  const std::string ext = lowerExtension(path);
  if (ext == ".bvh") {
    // loadBvh's steps, with the reader's option.
    Clip clip =
        clipFromBvh(readBvhDocument(path, {.keepCompleteFrames = options.keepCompleteFrames}),
                    {.positionConvention = options.positionConvention});
    clip.name = path.stem().string();
    clip.sourcePath = path.string();
    return clip;
  }
  if (!isLoadableClip(path)) {
    throw FileError(
        path.string(), 0,
        "unsupported file type '" + ext + "' (supported: .bvh, .gltf, .glb, .fbx, .dae)");
  }
  return loadWithAssimp(path, {.framesPerSecond = options.framesPerSecond, .animation = 0});
}

bool isCutShort(const Clip& clip) {
  return std::any_of(clip.warnings.begin(), clip.warnings.end(), [](const std::string& w) {
    return w.find(kMotionBlockCutShort) != std::string::npos;
  });
}

}  // namespace chaoreo
