#pragma once
// What a user chooses when exporting a clip, shared by every format (docs/export.md).
// A GUI dialog fills one of these; the CLI builds it from its flags.

#include <optional>
#include <string>

#include "core/util/frame_span.h"

namespace chaoreo {

// Which world axis points up in the clip being exported. Exports are always Y-up (glTF
// requires it, BVH assumes it), so a Z-up clip is turned -90° about X on the way out.
enum class UpAxis { Y, Z };

struct ExportOptions {
  std::optional<FrameSpan> range;            // frames [begin, end); nullopt: every frame
  std::optional<double> framesPerSecond;     // nullopt: the clip's own rate; else resampled (slerp)
  double scale = 1.0;                        // multiplies every length, e.g. 0.01 for cm -> m
  UpAxis sourceUp = UpAxis::Y;               // the clip's up axis; the file is Y-up
  std::optional<std::string> rotationOrder;  // BVH only, e.g. "ZXY"; nullopt keeps each joint's
  bool mesh = false;                         // glTF only: a skinned capsule per bone
};

}  // namespace chaoreo
