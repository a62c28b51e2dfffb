#pragma once
// A clip as read, before its frames are converted. The sampling pass of training needs a
// clip's skeleton, its length and the few frames the sample takes; a source that can give
// those without converting every frame (BVH: the channel values parsed, quaternions made for
// the chosen rows only) offers readings, and the first pass over a large library then costs
// the parse, not the conversion (training_job.h).

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

class ClipReading {
 public:
  virtual ~ClipReading() = default;
  virtual const Skeleton& skeleton() const = 0;
  virtual int frameCount() const = 0;
  virtual const std::vector<std::string>& warnings() const = 0;
  // The whole clip when it is in memory; null when only frames() can make it.
  virtual const Clip* whole() const = 0;
  // A clip of the frames `which` (ascending, in [0, frameCount())), in that order; each
  // frame's rotations are those of the whole clip, up to sign.
  virtual Clip frames(std::span<const int> which) const = 0;
};

// A clip in memory as a reading.
class WholeClipReading final : public ClipReading {
 public:
  explicit WholeClipReading(const Clip& clip) : clip_(clip) {}
  const Skeleton& skeleton() const override { return clip_.skeleton; }
  int frameCount() const override { return clip_.motion.frameCount(); }
  const std::vector<std::string>& warnings() const override { return clip_.warnings; }
  const Clip* whole() const override { return &clip_; }
  Clip frames(std::span<const int> which) const override;

 private:
  const Clip& clip_;
};

// A source whose clips can be had as readings (ClipFileSource); training asks for one by
// dynamic_cast and falls back to whole clips.
class ClipReadingSource {
 public:
  virtual ~ClipReadingSource() = default;
  // As ClipSource::withClip, with the clip not converted yet.
  virtual void withReading(std::size_t index,
                           const std::function<void(const ClipReading&)>& use) const = 0;
};

}  // namespace chaoreo
