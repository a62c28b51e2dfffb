#pragma once
// Small hand-made clips for grammar tests: a three-joint chain whose motion is known exactly.

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/motion/motion.h"

namespace chaoreo::testing {

// root -> upper -> lower. The root turns about y, "upper" swings about x, "lower" never moves
// (a static joint). Frame f of clip `phase` uses angle (f + phase) * step.
inline Clip chainClip(std::string name, int frames, double phase = 0, double step = 0.05) {
  Clip clip;
  clip.name = std::move(name);
  Joint root{"root",
             -1,
             Eigen::Vector3d::Zero(),
             {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
              Channel::Xrotation, Channel::Yrotation}};
  Joint upper{"upper",
              0,
              Eigen::Vector3d(0, 1, 0),
              {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}};
  Joint lower{"lower",
              1,
              Eigen::Vector3d(0, 1, 0),
              {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}};
  clip.skeleton.joints = {root, upper, lower};
  clip.skeleton.endSites = {EndSite{2, Eigen::Vector3d(0, 1, 0)}};
  clip.motion = Motion(clip.skeleton, frames, 1.0 / 30.0);
  for (int f = 0; f < frames; ++f) {
    const double t = (f + phase) * step;
    clip.motion.rotation(0, f) = Eigen::AngleAxisd(std::sin(t) * 1.5, Eigen::Vector3d::UnitY());
    clip.motion.rotation(1, f) = Eigen::AngleAxisd(std::sin(2.3 * t), Eigen::Vector3d::UnitX());
    clip.motion.rotation(2, f) =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  }
  return clip;
}

}  // namespace chaoreo::testing
