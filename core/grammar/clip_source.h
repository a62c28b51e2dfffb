#pragma once
// Where training reads its clips: one at a time, by index, never all at once, so that a
// motion library larger than memory can be trained on (TrainingJob reads a source once for a
// sample of postures and, when the corpus is larger than the sample, once more for the counts).

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

class ClipSource {
 public:
  virtual ~ClipSource() = default;
  virtual std::size_t clipCount() const = 0;
  // The clip's name in messages and in the model's source list (its path, for a file).
  virtual std::string clipLabel(std::size_t index) const = 0;
  // Calls `use` with clip `index`, which lives only for the call. Called from several threads
  // at once for different clips. Throws (FileError, std::runtime_error, ...) when the clip
  // cannot be read; what `use` throws passes through.
  virtual void withClip(std::size_t index, const std::function<void(const Clip&)>& use) const = 0;
};

// The label training and Corpus give a clip: its source path, else its name.
std::string clipLabelOf(const Clip& clip);

// Clips already in memory (a Corpus); the span must outlive the source.
class ClipSpanSource final : public ClipSource {
 public:
  explicit ClipSpanSource(std::span<const Clip> clips) : clips_(clips) {}
  std::size_t clipCount() const override { return clips_.size(); }
  std::string clipLabel(std::size_t index) const override;
  void withClip(std::size_t index, const std::function<void(const Clip&)>& use) const override;

 private:
  std::span<const Clip> clips_;
};

// Clips shared with their owner (the editor's open clips), so that training copies none.
class SharedClipSource final : public ClipSource {
 public:
  explicit SharedClipSource(std::vector<std::shared_ptr<const Clip>> clips)
      : clips_(std::move(clips)) {}
  std::size_t clipCount() const override { return clips_.size(); }
  std::string clipLabel(std::size_t index) const override;
  void withClip(std::size_t index, const std::function<void(const Clip&)>& use) const override;

 private:
  std::vector<std::shared_ptr<const Clip>> clips_;
};

}  // namespace chaoreo
