#pragma once
// A BVH file whose motion block ends inside a frame (a copy or download cut short): its
// complete frames are good motion, the cut one is not. The reader throws this, naming the file
// and line, unless asked to keep the complete frames (BvhReadOptions), so that a caller who can
// ask the user (the editor's Open) offers those frames instead of refusing the whole file.

#include <string>
#include <string_view>

#include "core/io/file_error.h"

namespace chaoreo {

// How the reader's error and warning describe the cut (the warning is how a loaded Clip says
// it was cut: isCutShort in clip_loader.h).
inline constexpr std::string_view kMotionBlockCutShort = "the motion block is cut short";

class CutMotionError : public FileError {
 public:
  CutMotionError(std::string path, int line, std::string problem, int completeFrames,
                 int declaredFrames)
      : FileError(std::move(path), line, std::move(problem)),
        completeFrames_(completeFrames),
        declaredFrames_(declaredFrames) {}

  int completeFrames() const { return completeFrames_; }
  int declaredFrames() const { return declaredFrames_; }  // the header's Frames:

 private:
  int completeFrames_;
  int declaredFrames_;
};

}  // namespace chaoreo
