#pragma once
// Writes BVH text, and turns a Clip back into BVH channels.

#include <filesystem>
#include <optional>
#include <string>

#include "core/io/bvh_document.h"
#include "core/motion/motion.h"
#include "core/util/progress.h"

namespace chaoreo {

// Text of `doc`: tab-indented hierarchy, LF line endings, values with 6 decimals.
// Throws Cancelled when `progress` is cancelled (polled every few hundred rows).
std::string formatBvh(const BvhDocument& doc, const Progress& progress = {});

struct BvhExportOptions {
  // Replace every joint's rotation channels with this order (e.g. "ZXY"); nullopt keeps each
  // joint's own layout.
  std::optional<std::string> rotationOrder;
};

// Channel values for `clip` in its skeleton's layout (or the chosen rotation order). Euler
// angles are picked frame by frame closest to the previous frame's, so curves stay
// continuous (no ±180° flips) in the tools that read them.
// Throws Cancelled when `progress` is cancelled (polled per joint).
BvhDocument bvhFromClip(const Clip& clip, const BvhExportOptions& options = {},
                        const Progress& progress = {});

// formatBvh(bvhFromClip(clip)) written atomically.
void saveBvh(const std::filesystem::path& path, const Clip& clip, const BvhExportOptions& options = {});

}  // namespace chaoreo
