#include "ui/vocabulary/posture_thumbnail.h"

#include <QPainter>
#include <algorithm>

#include "core/motion/forward_kinematics.h"
#include "core/motion/posture.h"
#include "core/motion/skeleton.h"

namespace chaoreo {

QPixmap postureThumbnail(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                         int size) {
  QPixmap pixmap(size, size);
  pixmap.fill(QColor(30, 33, 40));
  Posture posture = restPosture(skeleton);
  if (joint < 0 || joint >= skeleton.jointCount()) return pixmap;
  posture.rotations[static_cast<std::size_t>(joint)] = rotation;
  const WorldPose pose = forwardKinematics(skeleton, posture);
  // Which joints hang below `joint` (parents come first, so one pass finds them).
  std::vector<bool> turned(static_cast<std::size_t>(skeleton.jointCount()), false);
  turned[static_cast<std::size_t>(joint)] = true;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.joints[static_cast<std::size_t>(j)].parent;
    if (parent >= 0 && turned[static_cast<std::size_t>(parent)])
      turned[static_cast<std::size_t>(j)] = true;
  }
  // Front view: x across, the skeleton's up axis (y in BVH) up; fitted to the picture.
  Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
  for (const auto& p : pose.jointPositions) {
    lo = lo.cwiseMin(Eigen::Vector2d(p.x(), p.y()));
    hi = hi.cwiseMax(Eigen::Vector2d(p.x(), p.y()));
  }
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-9});
  const Eigen::Vector2d centre = (lo + hi) / 2;
  const double scale = (size - 8) / extent;
  auto at = [&](const Eigen::Vector3d& p) {
    return QPointF(size / 2.0 + (p.x() - centre.x()) * scale,
                   size / 2.0 - (p.y() - centre.y()) * scale);
  };
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.joints[static_cast<std::size_t>(j)].parent;
    if (parent < 0) continue;
    const bool lit = turned[static_cast<std::size_t>(j)] && j != joint;
    painter.setPen(QPen(lit ? QColor(255, 190, 70) : QColor(170, 180, 200), lit ? 2.2 : 1.2));
    painter.drawLine(at(pose.jointPositions[static_cast<std::size_t>(parent)]),
                     at(pose.jointPositions[static_cast<std::size_t>(j)]));
  }
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 120, 60));
  painter.drawEllipse(at(pose.jointPositions[static_cast<std::size_t>(joint)]), 2.5, 2.5);
  return pixmap;
}

}  // namespace chaoreo
