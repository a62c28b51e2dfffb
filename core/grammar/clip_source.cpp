#include "core/grammar/clip_source.h"

namespace chaoreo {

std::string clipLabelOf(const Clip& clip) {
  return clip.sourcePath.empty() ? clip.name : clip.sourcePath;
}

std::string ClipSpanSource::clipLabel(std::size_t index) const {
  return clipLabelOf(clips_[index]);
}

void ClipSpanSource::withClip(std::size_t index,
                              const std::function<void(const Clip&)>& use) const {
  use(clips_[index]);
}

std::string SharedClipSource::clipLabel(std::size_t index) const {
  return clipLabelOf(*clips_.at(index));
}

void SharedClipSource::withClip(std::size_t index,
                                const std::function<void(const Clip&)>& use) const {
  use(*clips_.at(index));
}

}  // namespace chaoreo
