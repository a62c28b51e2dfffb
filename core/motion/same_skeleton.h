#pragma once
// The one test of "these clips share a skeleton": the same joints in the same order, with the
// same parents and channels — what a training corpus needs (core/grammar/corpus.h refuses
// anything else, naming firstDifference). The editor uses it to pick the clips it trains on.

#include "core/motion/skeleton.h"

namespace chaoreo {

inline bool sameSkeleton(const Skeleton& a, const Skeleton& b) {
  return !firstDifference(a, b).has_value();
}

}  // namespace chaoreo
