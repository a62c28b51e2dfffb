#pragma once
// BVH files as a training ClipSource: each read when training asks for it and dropped after,
// so memory holds one clip per worker whatever the library's size.

#include <filesystem>
#include <vector>

#include "core/grammar/clip_reading.h"
#include "core/grammar/clip_source.h"
#include "core/io/bvh_import.h"

namespace chaoreo {

class ClipFileSource final : public ClipSource, public ClipReadingSource {
 public:
  explicit ClipFileSource(std::vector<std::filesystem::path> files, BvhImportOptions options = {})
      : files_(std::move(files)), options_(options) {}
  std::size_t clipCount() const override { return files_.size(); }
  std::string clipLabel(std::size_t index) const override { return files_.at(index).string(); }
  // Throws FileError for a file that cannot be read or parsed, std::runtime_error
  // ("PATH: the clip has no frames") for one with nothing to learn from.
  void withClip(std::size_t index, const std::function<void(const Clip&)>& use) const override;
  // The channel values parsed; frames converted only when asked for (same errors).
  void withReading(std::size_t index,
                   const std::function<void(const ClipReading&)>& use) const override;

 private:
  std::vector<std::filesystem::path> files_;
  BvhImportOptions options_;
};

// The BVH files of `inputs`: a file as given; a folder's *.bvh (any case), with --recursive
// its subfolders' too, sorted by path so that training is reproducible. Throws FileError for
// an input that does not exist.
std::vector<std::filesystem::path> collectBvhFiles(const std::vector<std::filesystem::path>& inputs,
                                                   bool recursive);

}  // namespace chaoreo
