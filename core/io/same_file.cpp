#include "core/io/same_file.h"

#include <sys/stat.h>

namespace chaoreo {

bool isSameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {};
  struct stat sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::optional<std::filesystem::path> inputOverwrittenBy(
    std::span<const std::filesystem::path> outputs, std::span<const std::filesystem::path> inputs) {
  for (const auto& input : inputs) {
    for (const auto& output : outputs) {
      if (isSameFile(output, input)) return input;
    }
  }
  return std::nullopt;
}

}  // namespace chaoreo
