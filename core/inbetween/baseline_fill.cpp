#include "core/inbetween/baseline_fill.h"

#include <stdexcept>

namespace chaoreo {

namespace {

void checkGap(const Motion& motion, const Gap& gap, int lastReadable) {
  if (gap.before < 0 || gap.after <= gap.before || lastReadable >= motion.frameCount()) {
    throw std::invalid_argument("in-betweening baseline: the gap lies outside the motion");
  }
}

}  // namespace

void fillZeroVelocity(Motion& motion, const Gap& gap) {
  checkGap(motion, gap, gap.after - 1);
  for (int j = 0; j < motion.jointCount(); ++j) {
    auto rotations = motion.rotations(j);
    for (int f = gap.before + 1; f < gap.after; ++f) rotations[f] = rotations[gap.before];
    if (!motion.hasTranslation(j)) continue;
    auto translations = motion.translations(j);
    for (int f = gap.before + 1; f < gap.after; ++f) translations[f] = translations[gap.before];
  }
}

void fillInterpolation(Motion& motion, const Gap& gap) {
  checkGap(motion, gap, gap.after);
  for (int j = 0; j < motion.jointCount(); ++j) {
    auto rotations = motion.rotations(j);
    const Eigen::Quaterniond from = rotations[gap.before];
    const Eigen::Quaterniond to = rotations[gap.after];
    for (int f = gap.before + 1; f < gap.after; ++f) rotations[f] = from.slerp(gap.weight(f), to);
    if (!motion.hasTranslation(j)) continue;
    auto translations = motion.translations(j);
    const Eigen::Vector3d a = translations[gap.before];
    const Eigen::Vector3d b = translations[gap.after];
    for (int f = gap.before + 1; f < gap.after; ++f) {
      translations[f] = a + gap.weight(f) * (b - a);
    }
  }
}

}  // namespace chaoreo
