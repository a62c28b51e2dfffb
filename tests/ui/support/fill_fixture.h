#pragma once
// Hand-made fills for the editor's workflow tests: a fill over frames [begin, begin + 3) that
// holds `source`'s first posture, and the short modern-dance take they are laid on.

#include <memory>

#include "core/io/bvh_import.h"
#include "core/motion/motion.h"
#include "core/project/project.h"
#include "tests/support/corpus.h"

namespace chaoreo::testing {

// The first 240 frames of the modern-dance take 005_02, loaded once.
inline std::shared_ptr<const Clip> shortDanceClip() {
  static const auto clip = std::make_shared<const Clip>(
      sliceClip(loadBvh(corpusFile("cmu-modern-dance-iclone/005_02.bvh")), 0, 240));
  return clip;
}

inline ProjectFill postureFill(const Clip& source, int begin) {
  const Posture posture = source.motion.posture(source.skeleton, 0);
  ProjectFill f;
  f.transitionIndex = begin + 1;
  f.begin = begin;
  f.end = begin + 3;
  for (int i = 0; i < 3; ++i) {
    f.rotations.push_back(posture.rotations);
    f.translations.push_back(posture.translations);
  }
  return f;
}

}  // namespace chaoreo::testing
