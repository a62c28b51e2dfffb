#pragma once
// Reads BVH text. Tolerant of what real files do (any line endings, tabs, blank lines,
// per-joint rotation orders, 3 or 6 channels anywhere, leaves without End Site, a Frames:
// count that disagrees with the rows present: a warning; a file cut inside a frame: its
// complete frames, when asked). Strict about what would give
// garbage: every malformed input throws FileError naming the file, line and problem.

#include <filesystem>
#include <string_view>

#include "core/io/bvh_document.h"

namespace chaoreo {

struct BvhReadOptions {
  // A motion block that ends inside a frame (the file cut short) is refused as CutMotionError
  // (cut_motion_error.h); with this set, the frames before the cut are kept and a warning
  // names the file, the line and how many frames were kept of how many declared.
  bool keepCompleteFrames = false;
};

// `sourceName` is only used in messages.
BvhDocument parseBvh(std::string_view text, std::string_view sourceName,
                     const BvhReadOptions& options = {});
BvhDocument readBvhDocument(const std::filesystem::path& path, const BvhReadOptions& options = {});

}  // namespace chaoreo
