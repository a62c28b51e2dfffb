#pragma once
// A lock that serialises writers of one output: flock(2) on a hidden lock file beside it
// (".<name>.lock", kept afterwards so that every writer locks the same inode). Two exports
// to one .gltf at once would otherwise interleave their .bin and .gltf renames and leave one
// clip's .gltf beside the other's .bin.

#include <filesystem>

namespace chaoreo {

class OutputLock {
 public:
  // Blocks until no other process (or thread) holds the lock of `output`. Throws FileError
  // when the lock file cannot be created (a read-only folder cannot be written anyway).
  explicit OutputLock(const std::filesystem::path& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static std::filesystem::path lockPathFor(const std::filesystem::path& output);

 private:
  int fd_ = -1;
};

}  // namespace chaoreo
