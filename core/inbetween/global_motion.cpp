#include "core/inbetween/global_motion.h"

#include <cassert>

#include "core/motion/forward_kinematics.h"

namespace chaoreo {

GlobalMotion globalMotion(const Skeleton& skeleton, const Motion& motion, int begin, int end) {
  assert(0 <= begin && begin <= end && end <= motion.frameCount());
  GlobalMotion out;
  out.frames = end - begin;
  out.joints = skeleton.jointCount();
  out.rotations.reserve(static_cast<std::size_t>(out.frames) * out.joints);
  out.positions.reserve(static_cast<std::size_t>(out.frames) * out.joints);
  for (int f = begin; f < end; ++f) {
    const WorldPose pose = forwardKinematics(skeleton, motion.posture(skeleton, f));
    out.rotations.insert(out.rotations.end(), pose.jointRotations.begin(), pose.jointRotations.end());
    out.positions.insert(out.positions.end(), pose.jointPositions.begin(), pose.jointPositions.end());
  }
  return out;
}

}  // namespace chaoreo
