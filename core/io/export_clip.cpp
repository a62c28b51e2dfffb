#include "core/io/export_clip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/io/bvh_writer.h"
#include "core/io/export_prepare.h"
#include "core/io/file_error.h"
#include "core/io/finite_check.h"
#include "core/io/gltf_writer.h"
#include "core/io/output_budget.h"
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
  validateExportOptions(clip, options);
  {
    // Resampling to --fps 10000 multiplies the frames: check the size before allocating.
    const int begin = options.range ? options.range->begin : 0;
    const int end = options.range ? options.range->end : clip.motion.frameCount();
    double frames = end - begin;
    if (options.framesPerSecond)
      frames = std::floor((frames - 1) * clip.motion.frameTime() * *options.framesPerSecond) + 1;
    checkClipOutputSize(clip.skeleton, static_cast<std::int64_t>(std::min(frames, 1e15)),
                        "the exported clip");
  }
  progress.check();
  progress.report(0.0, "preparing");
  const Clip prepared = prepareClipForExport(clip, options);
  requireFiniteClip(prepared);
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
  result.files = saveGltf(path, prepared, gltf, inner);
  return result;
}

}  // namespace chaoreo
