#include "core/io/export_clip.h"

#include <stdexcept>

#include "core/io/bvh_writer.h"
#include "core/io/export_prepare.h"
#include "core/io/file_error.h"
#include "core/io/gltf_writer.h"
#include "core/io/text_file.h"

namespace chaoreo {

ExportResult exportClip(const Clip& clip, const std::filesystem::path& path,
                        const ExportOptions& options, const Progress& progress) {
  const std::optional<ExportFormat> format = exportFormatForPath(path);
  if (!format) {
    throw FileError(path.string(), 0, "cannot export to this file type (use .bvh, .gltf or .glb)");
  }
  if (*format == ExportFormat::Bvh && options.mesh) {
    throw std::invalid_argument("a mesh can only be exported to glTF (.gltf or .glb)");
  }
  if (*format != ExportFormat::Bvh && options.rotationOrder) {
    throw std::invalid_argument("a rotation order applies to BVH only (glTF stores quaternions)");
  }
  progress.check();
  progress.report(0.0, "preparing");
  const Clip prepared = prepareClipForExport(clip, options);
  progress.check();

  ExportResult result;
  result.format = *format;
  result.frames = prepared.motion.frameCount();
  result.framesPerSecond = 1.0 / prepared.motion.frameTime();
  result.joints = prepared.skeleton.jointCount();
  if (*format == ExportFormat::Bvh) {
    progress.report(0.1, "writing");
    const std::string text =
        formatBvh(bvhFromClip(prepared, {.rotationOrder = options.rotationOrder}, progress),
                  progress);
    progress.check();
    writeFileAtomically(path, text);
    result.files.push_back(path);
    progress.report(1.0, "done");
    return result;
  }
  const GltfWriteOptions gltf{
      .container = *format == ExportFormat::Glb ? GltfContainer::Binary : GltfContainer::Separate,
      .mesh = options.mesh};
  // Progress of the glTF writer maps onto 10%..100% of the whole export.
  Progress inner = progress;
  inner.onProgress = [&progress](double fraction, std::string_view stage) {
    progress.report(0.1 + 0.9 * fraction, stage);
  };
  saveGltf(path, prepared, gltf, inner);
  if (*format == ExportFormat::Gltf) result.files.push_back(gltfBinPath(path));
  result.files.push_back(path);
  return result;
}

}  // namespace chaoreo
