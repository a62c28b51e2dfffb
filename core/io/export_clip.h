#pragma once
// The one export entry point, for the CLI and the GUI's File -> Export dialog alike: picks
// BVH or glTF by the output's extension, applies the options, writes, reports progress.

#include <filesystem>
#include <vector>

#include "core/io/export_format.h"
#include "core/io/export_options.h"
#include "core/motion/motion.h"
#include "core/util/progress.h"

namespace chaoreo {

struct ExportResult {
  ExportFormat format = ExportFormat::Bvh;
  std::vector<std::filesystem::path> files;  // everything written (.gltf and its .bin)
  int frames = 0;                            // after range and resampling
  double framesPerSecond = 0.0;
  int joints = 0;
};

// Throws FileError for an unsupported extension or a file that cannot be written,
// std::invalid_argument for options that do not fit the clip or the format (a rotation order
// for glTF, a mesh for BVH), Cancelled when progress.cancelRequested is set. Nothing is
// written unless the whole export succeeds; a .gltf and its .bin are published as a pair
// (gltf_writer.h), so a failure leaves the old pair whole.
ExportResult exportClip(const Clip& clip, const std::filesystem::path& path,
                        const ExportOptions& options = {}, const Progress& progress = {});

}  // namespace chaoreo
