#pragma once
// A clip as the editor holds it: the immutable motion (shared with loader threads and
// commands without copying) plus what the viewer needs to know about its whole take.

#include <memory>

#include "core/motion/motion.h"
#include "render/clip_extent.h"

namespace chaoreo {

struct LoadedClip {
  std::shared_ptr<const Clip> clip;
  ClipExtent extent;  // floor, bounding box and root path over the take
};

// Measures the extent; safe to call off the GUI thread.
LoadedClip makeLoadedClip(Clip clip);

}  // namespace chaoreo
