#include "ui/document/training_clips.h"

#include <algorithm>

#include "core/motion/same_skeleton.h"
#include "ui/document/document.h"

namespace chaoreo {

std::vector<int> trainingClips(const Document& document, QStringList* skipped) {
  std::vector<int> marked;
  for (int i = 0; i < document.clipCount(); ++i) {
    if (document.isTraining(i) && !document.isDerived(i)) marked.push_back(i);
  }
  if (marked.empty()) return {};
  const auto skeletonOf = [&](int clip) -> const Skeleton& {
    return document.clip(clip).clip->skeleton;
  };
  const int active = document.activeClipIndex();
  int reference = -1;
  std::size_t largest = 0;
  for (int candidate : marked) {
    const auto size =
        static_cast<std::size_t>(std::count_if(marked.begin(), marked.end(), [&](int i) {
          return sameSkeleton(skeletonOf(i), skeletonOf(candidate));
        }));
    if (size > largest || (size == largest && candidate == active)) {
      largest = size;
      reference = candidate;
    }
  }
  std::vector<int> chosen;
  for (int i : marked) {
    if (sameSkeleton(skeletonOf(i), skeletonOf(reference))) {
      chosen.push_back(i);
    } else if (skipped) {
      *skipped << QString::fromStdString(document.clip(i).clip->name);
    }
  }
  return chosen;
}

}  // namespace chaoreo
