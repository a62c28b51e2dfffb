#pragma once
// A small front-view stick figure of a skeleton in its rest pose with one joint turned to a
// given rotation, the turned limb in colour: the vocabulary editor's preview of a state.

#include <Eigen/Geometry>
#include <QPixmap>

namespace chaoreo {

struct Skeleton;

QPixmap postureThumbnail(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                         int size = 56);

}  // namespace chaoreo
