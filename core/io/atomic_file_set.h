#pragma once
// Crash-safe writes of outputs made of several files (a .gltf and its .bin, a variation's BVH
// and its sidecar, a project and its model). Every file is written to a temporary name beside
// it ("<path>.tmp-<pid>", the name removeStaleSaveTemporaries knows) and flushed to disk before
// any of them replaces an existing file, so a full disk, a failed write or a kill before the
// first rename leaves the old set exactly as it was.

#include <filesystem>
#include <span>
#include <string_view>

namespace chaoreo {

struct PendingFile {
  std::filesystem::path path;
  std::string_view contents;
};

// Writes `files`, then renames them into place in the given order (put the file a reader opens
// first, the one that names the others, last) and flushes the folders. When a rename fails, the
// files already renamed are put back as they were (a hard link to each old file is kept until
// the set is published) and FileError names the file; nothing new is left behind. Only a crash
// between two renames can leave part of a new set, which is why formats with fixed names record
// a checksum of their partner file (docs/limits.md, "Outputs").
void writeFileSetAtomically(std::span<const PendingFile> files);

// The temporary name a write of `path` by this process uses.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

}  // namespace chaoreo
