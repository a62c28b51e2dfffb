#pragma once
// A state's picture in the vocabulary editor: the skeleton in its rest pose with one joint
// turned to the state's rotation, drawn from the front and from the side (a turn towards or
// away from the viewer is invisible from the front alone), each view framed on the turned limb
// (the joint, its parent bone and everything below it) with the rest of the body faint around
// it: at a whole-body framing a wrist's states were a few pixels apart.

#include <Eigen/Geometry>
#include <QPixmap>

namespace chaoreo {

struct Skeleton;

// Front and side views of `height` pixels each, side by side: 2 * height wide.
QPixmap postureThumbnail(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                         int height = 96);

// The colour the turned limb is drawn in (tests find it in the picture).
QColor turnedLimbColor();

}  // namespace chaoreo
