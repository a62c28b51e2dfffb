#pragma once
// Whole-file reads and crash-safe writes shared by every file format.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace chaoreo {

// Largest file any reader accepts (checked before allocating): 1 GiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{1} << 30;

// Reads the whole file; throws FileError if it is missing, unreadable or over the limit.
std::string readWholeFile(const std::filesystem::path& path,
                          std::uintmax_t maxBytes = kMaxInputFileBytes);

// Writes `contents` to a temporary file beside `path`, flushes it to disk, then renames it
// over `path`: a reader (or a crash) sees either the old file or the new one, never half.
// Throws FileError on failure, leaving any existing file untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace chaoreo
