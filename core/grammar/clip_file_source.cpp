#include "core/grammar/clip_file_source.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

#include "core/io/bvh_reader.h"
#include "core/io/file_error.h"

namespace chaoreo {

void ClipFileSource::withClip(std::size_t index,
                              const std::function<void(const Clip&)>& use) const {
  const std::filesystem::path& path = files_.at(index);
  const Clip clip = loadBvh(path, options_);
  // A clip without frames has nothing to learn from: as vary, it is refused, never counted
  // silently as part of the corpus.
  if (clip.motion.frameCount() < 1)
    throw std::runtime_error(path.string() + ": the clip has no frames");
  use(clip);
}

namespace {

// A parsed BVH document whose frames become quaternions only when the sample takes them.
class BvhReading final : public ClipReading {
 public:
  BvhReading(const std::filesystem::path& path, BvhDocument doc, const BvhImportOptions& options)
      : path_(path), doc_(std::move(doc)), options_(options) {
    // The convention is the whole file's, so that a few frames convert as they would in it.
    if (!options_.positionConvention)
      options_.positionConvention = detectPositionConvention(doc_).convention;
  }
  const Skeleton& skeleton() const override { return doc_.skeleton; }
  int frameCount() const override { return doc_.frameCount; }
  const std::vector<std::string>& warnings() const override { return doc_.warnings; }
  const Clip* whole() const override { return nullptr; }
  Clip frames(std::span<const int> which) const override {
    Clip clip;
    if (static_cast<int>(which.size()) == doc_.frameCount) {
      clip = clipFromBvh(doc_, options_);
    } else {
      BvhDocument rows;
      rows.skeleton = doc_.skeleton;
      rows.frameTime = doc_.frameTime;
      rows.warnings = doc_.warnings;
      rows.frameCount = static_cast<int>(which.size());
      const auto stride = static_cast<std::size_t>(doc_.skeleton.channelCount());
      rows.values.reserve(which.size() * stride);
      for (const int f : which) {
        const auto begin = doc_.values.begin() + static_cast<std::ptrdiff_t>(f * stride);
        rows.values.insert(rows.values.end(), begin, begin + static_cast<std::ptrdiff_t>(stride));
      }
      clip = clipFromBvh(rows, options_);
    }
    clip.name = path_.stem().string();
    clip.sourcePath = path_.string();
    return clip;
  }

 private:
  const std::filesystem::path& path_;
  BvhDocument doc_;
  BvhImportOptions options_;
};

bool isBvh(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bvh";
}

template <class Iterator>
void addFolder(Iterator it, std::vector<std::filesystem::path>& found) {
  std::vector<std::filesystem::path> here;
  for (const std::filesystem::directory_entry& entry : it) {
    std::error_code error;
    if (entry.is_regular_file(error) && isBvh(entry.path())) here.push_back(entry.path());
  }
  std::sort(here.begin(), here.end());
  found.insert(found.end(), here.begin(), here.end());
}

}  // namespace

std::vector<std::filesystem::path> collectBvhFiles(const std::vector<std::filesystem::path>& inputs,
                                                   bool recursive) {
  std::vector<std::filesystem::path> found;
  for (const std::filesystem::path& input : inputs) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(input, error);
    if (error || !std::filesystem::exists(status))
      throw FileError(input.string(), 0, "no such file");
    if (!std::filesystem::is_directory(status)) {
      found.push_back(input);
      continue;
    }
    // A folder that cannot be listed is the user's to fix: say so rather than train on less.
    try {
      if (recursive) {
        addFolder(std::filesystem::recursive_directory_iterator(
                      input, std::filesystem::directory_options::skip_permission_denied),
                  found);
      } else {
        addFolder(std::filesystem::directory_iterator(input), found);
      }
    } catch (const std::filesystem::filesystem_error& e) {
      throw FileError(input.string(), 0, e.code().message());
    }
  }
  return found;
}

void ClipFileSource::withReading(std::size_t index,
                                 const std::function<void(const ClipReading&)>& use) const {
  const std::filesystem::path& path = files_.at(index);
  BvhDocument doc = readBvhDocument(path);
  if (doc.frameCount < 1) throw std::runtime_error(path.string() + ": the clip has no frames");
  use(BvhReading(path, std::move(doc), options_));
}

}  // namespace chaoreo
