#pragma once
// Applies the format-independent export options to a clip: frame range, frame rate, scale
// and up axis. Every writer then writes the prepared clip as it is.

#include "core/io/export_options.h"
#include "core/motion/motion.h"

namespace chaoreo {

// Throws std::invalid_argument naming the option when one is out of range (a range outside
// the clip or empty, a scale that is not finite and positive, a bad frame rate).
void validateExportOptions(const Clip& clip, const ExportOptions& options);

// In order: slice to the range, resample to the frame rate, scale every length, turn a Z-up
// clip to Y-up (by rotating the root joints; rest offsets below them are local). Validates first.
Clip prepareClipForExport(const Clip& clip, const ExportOptions& options);

}  // namespace chaoreo
