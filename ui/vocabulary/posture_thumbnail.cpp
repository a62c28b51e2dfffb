#include "ui/vocabulary/posture_thumbnail.h"

#include <QCoreApplication>
#include <QPainter>
#include <algorithm>

#include "core/motion/forward_kinematics.h"
#include "core/motion/posture.h"
#include "core/motion/skeleton.h"

namespace chaoreo {
namespace {

// One view: world points to picture points along two axes (x across, y up; or z across).
struct View {
  int across = 0;  // the world axis drawn left to right
  QRectF pane;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double scale = 1.0;

  QPointF at(const Eigen::Vector3d& p) const {
    return {pane.center().x() + (p[across] - centre.x()) * scale,
            pane.center().y() - (p.y() - centre.y()) * scale};
  }
};

// Frames the view on `points` (the turned limb), at least `minExtent` wide and tall.
View frameOn(int across, const QRectF& pane, const std::vector<Eigen::Vector3d>& points,
             double minExtent) {
  Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
  for (const auto& p : points) {
    lo = lo.cwiseMin(Eigen::Vector2d(p[across], p.y()));
    hi = hi.cwiseMax(Eigen::Vector2d(p[across], p.y()));
  }
  View view;
  view.across = across;
  view.pane = pane;
  view.centre = (lo + hi) / 2;
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), minExtent});
  view.scale = (pane.height() * 0.8) / extent;
  return view;
}

}  // namespace

QColor turnedLimbColor() {
  return {255, 190, 70};
}

QPixmap postureThumbnail(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                         int height) {
  QPixmap pixmap(2 * height, height);
  pixmap.fill(QColor(30, 33, 40));
  if (joint < 0 || joint >= skeleton.jointCount()) return pixmap;
  Posture posture = restPosture(skeleton);
  posture.rotations[static_cast<std::size_t>(joint)] = rotation;
  const WorldPose pose = forwardKinematics(skeleton, posture);
  // Which joints hang below `joint` (parents come first, so one pass finds them).
  const std::size_t count = static_cast<std::size_t>(skeleton.jointCount());
  std::vector<bool> turned(count, false);
  turned[static_cast<std::size_t>(joint)] = true;
  for (std::size_t j = 0; j < count; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent >= 0 && turned[static_cast<std::size_t>(parent)]) turned[j] = true;
  }
  // The limb: the joint, its parent (the bone it turns from), what hangs below, their tips.
  std::vector<Eigen::Vector3d> limb;
  Eigen::Vector3d lo = pose.jointPositions.front(), hi = lo;
  for (std::size_t j = 0; j < count; ++j) {
    lo = lo.cwiseMin(pose.jointPositions[j]);
    hi = hi.cwiseMax(pose.jointPositions[j]);
    if (turned[j]) limb.push_back(pose.jointPositions[j]);
  }
  const int parent = skeleton.joints[static_cast<std::size_t>(joint)].parent;
  if (parent >= 0) limb.push_back(pose.jointPositions[static_cast<std::size_t>(parent)]);
  for (std::size_t e = 0; e < skeleton.endSites.size(); ++e) {
    if (turned[static_cast<std::size_t>(skeleton.endSites[e].joint)])
      limb.push_back(pose.endSitePositions[e]);
  }
  // A limb is never framed smaller than a fifth of the body: a finger stays in its hand.
  const double bodySize = std::max((hi - lo).maxCoeff(), 1e-9);

  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  const double width = std::max(1.2, height / 40.0);
  QFont font = painter.font();
  font.setPixelSize(std::max(8, height / 9));
  painter.setFont(font);
  for (const int across : {0, 2}) {  // front (x across), side (z across)
    const QRectF pane(across == 0 ? 0 : height, 0, height, height);
    const View view = frameOn(across, pane, limb, bodySize * 0.2);
    painter.save();
    painter.setClipRect(pane);
    for (std::size_t j = 0; j < count; ++j) {
      const int from = skeleton.joints[j].parent;
      if (from < 0) continue;
      const bool lit = turned[j] && static_cast<int>(j) != joint;
      painter.setPen(QPen(lit ? turnedLimbColor() : QColor(120, 128, 145),
                          lit ? 2.2 * width : width, Qt::SolidLine, Qt::RoundCap));
      painter.drawLine(view.at(pose.jointPositions[static_cast<std::size_t>(from)]),
                       view.at(pose.jointPositions[j]));
    }
    for (std::size_t e = 0; e < skeleton.endSites.size(); ++e) {
      const std::size_t from = static_cast<std::size_t>(skeleton.endSites[e].joint);
      if (!turned[from]) continue;
      painter.setPen(QPen(turnedLimbColor(), 2.2 * width, Qt::SolidLine, Qt::RoundCap));
      painter.drawLine(view.at(pose.jointPositions[from]), view.at(pose.endSitePositions[e]));
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 120, 60));
    painter.drawEllipse(view.at(pose.jointPositions[static_cast<std::size_t>(joint)]), 2.0 * width,
                        2.0 * width);
    painter.setPen(QColor(150, 156, 170));
    painter.drawText(pane.adjusted(3, 0, 0, -2), Qt::AlignLeft | Qt::AlignBottom,
                     across == 0 ? QCoreApplication::translate("PostureThumbnail", "front")
                                 : QCoreApplication::translate("PostureThumbnail", "side"));
    painter.restore();
  }
  painter.setPen(QColor(55, 60, 70));
  painter.drawLine(QPointF(height, 0), QPointF(height, height));
  return pixmap;
}

}  // namespace chaoreo
