#pragma once
// Reads BVH text. Tolerant of what real files do (any line endings, tabs, blank lines,
// per-joint rotation orders, 3 or 6 channels anywhere, leaves without End Site, a Frames:
// count that disagrees with the rows present: a warning). Strict about what would give
// garbage: every malformed input throws FileError naming the file, line and problem.

#include <filesystem>
#include <string_view>

#include "core/io/bvh_document.h"

namespace chaoreo {

// `sourceName` is only used in messages.
BvhDocument parseBvh(std::string_view text, std::string_view sourceName);
BvhDocument readBvhDocument(const std::filesystem::path& path);

}  // namespace chaoreo
