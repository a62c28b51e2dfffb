#pragma once
// Whether two paths name one file (same device and inode), however they are spelled: an
// output that is also an input would be overwritten while, or before, it is read
// (`vary a.bvh -o a.bvh` replaced its own source, and its sidecar then described a file that
// no longer existed).

#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace chaoreo {

// False when either does not exist.
bool isSameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// The first of `inputs` that is the same file as any of `outputs`, or nullopt.
std::optional<std::filesystem::path> inputOverwrittenBy(
    std::span<const std::filesystem::path> outputs, std::span<const std::filesystem::path> inputs);

}  // namespace chaoreo
