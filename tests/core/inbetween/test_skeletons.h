#pragma once
// Small skeletons for in-betweening tests.

#include <Eigen/Geometry>
#include <numbers>

#include "core/motion/motion.h"
#include "core/motion/posture.h"

namespace chaoreo::testing {

inline Eigen::Quaterniond rotationAbout(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis.normalized()));
}

// hip (root, 6 channels) -> lThigh -> lShin -> lFoot: a one-legged body 1 unit tall.
inline Skeleton oneLeg() {
  Skeleton s;
  const auto add = [&](const char* name, int parent, Eigen::Vector3d offset, bool root = false) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    if (root) {
      j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    }
    j.channels.insert(j.channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    s.joints.push_back(j);
  };
  add("hip", -1, Eigen::Vector3d(0, 1, 0), true);
  add("lThigh", 0, Eigen::Vector3d(0.1, 0, 0));
  add("lShin", 1, Eigen::Vector3d(0, -0.5, 0));
  add("lFoot", 2, Eigen::Vector3d(0, -0.5, 0));
  s.endSites.push_back({3, Eigen::Vector3d(0, 0, 0.1)});
  return s;
}

// oneLeg() with the knee bent: hip back 30 degrees, knee 50, ankle back 15 (about x).
inline Posture bentLeg(const Skeleton& s) {
  Posture p = restPosture(s);
  p.rotations[1] = rotationAbout(Eigen::Vector3d::UnitX(), -30.0);
  p.rotations[2] = rotationAbout(Eigen::Vector3d::UnitX(), 50.0);
  p.rotations[3] = rotationAbout(Eigen::Vector3d::UnitX(), -15.0);
  return p;
}

}  // namespace chaoreo::testing
