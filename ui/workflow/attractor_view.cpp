#include "ui/workflow/attractor_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <functional>

#include "core/chaos/voronoi_cells.h"
#include "ui/document/document.h"

namespace chaoreo {
namespace {
constexpr double kMargin = 14.0;
const QColor kReference(110, 170, 255);
const QColor kVariation(255, 140, 70);
}  // namespace

AttractorView::AttractorView(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setMinimumSize(240, 220);
  connect(document_, &Document::activeVariationChanged, this, [this] { rebuild(); });
  connect(document_, &Document::variationsChanged, this, [this] { rebuild(); });
}

void AttractorView::setCurrentFrame(int frame) {
  frame_ = frame;
  update();
}

void AttractorView::setProjection(Projection projection) {
  projection_ = projection;
  rebuild();
}

void AttractorView::setThreeD(bool threeD) {
  threeD_ = threeD;
  invalidateBackdrop();
}

void AttractorView::invalidateBackdrop() {
  backdrop_ = QPixmap();
  update();
}

void AttractorView::rebuild() {
  reference2d_.clear();
  trajectory2d_.clear();
  cells_.clear();
  clickedCell_ = -1;
  const int active = document_->activeVariation();
  if (active >= 0) {
    const GeneratedVariation& g = document_->variation(active);
    reference2d_ = project(g.reference, projection_);
    trajectory2d_ = project(g.trajectory, projection_);
    std::vector<Eigen::Vector2d> all = reference2d_;
    all.insert(all.end(), trajectory2d_.begin(), trajectory2d_.end());
    box_ = paddedBounds(all, 0.04);
    cells_ = buildVoronoiCells(reference2d_, box_).cells;
    Eigen::Vector3d lo = g.reference.front(), hi = g.reference.front();
    for (const auto& p : g.reference) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    for (const auto& p : g.trajectory) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    centre3d_ = (lo + hi) / 2;
    radius3d_ = std::max(1e-9, (hi - lo).norm() / 2);
  }
  invalidateBackdrop();
}

void AttractorView::resizeEvent(QResizeEvent*) {
  invalidateBackdrop();
}

// Keeps the aspect ratio of the data: one unit is as long across as it is up.
QPointF AttractorView::toWidget(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d size = box_.max - box_.min;
  const double scale =
      std::min((width() - 2 * kMargin) / size.x(), (height() - 2 * kMargin) / size.y());
  const double ox = (width() - scale * size.x()) / 2;
  const double oy = (height() - scale * size.y()) / 2;
  return {ox + (p.x() - box_.min.x()) * scale, height() - oy - (p.y() - box_.min.y()) * scale};
}

Eigen::Vector2d AttractorView::fromWidget(const QPointF& w) const {
  const Eigen::Vector2d size = box_.max - box_.min;
  const double scale =
      std::min((width() - 2 * kMargin) / size.x(), (height() - 2 * kMargin) / size.y());
  const double ox = (width() - scale * size.x()) / 2;
  const double oy = (height() - scale * size.y()) / 2;
  return {box_.min.x() + (w.x() - ox) / scale, box_.min.y() + (height() - oy - w.y()) / scale};
}

Eigen::Vector2d AttractorView::view3d(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = (p - centre3d_) / radius3d_;
  const double x1 = std::cos(yaw_) * q.x() - std::sin(yaw_) * q.y();
  const double y1 = std::sin(yaw_) * q.x() + std::cos(yaw_) * q.y();
  // z is up; pitch tilts the y axis away from the viewer.
  const double up = std::cos(pitch_) * q.z() + std::sin(pitch_) * y1;
  const double s = std::min(width(), height()) / 2.0 - kMargin;
  return {width() / 2.0 + s * x1, height() / 2.0 - s * up};
}

int AttractorView::cellAt(const QPointF& pos) const {
  if (threeD_ || cells_.empty()) return -1;
  const Eigen::Vector2d p = fromWidget(pos);
  if (!box_.contains(p)) return -1;
  // The cell of p is the nearest reference point's (that is what a Voronoi cell is).
  int best = -1;
  double bestDistance = 0;
  for (int i = 0; i < static_cast<int>(reference2d_.size()); ++i) {
    const double d = (reference2d_[i] - p).squaredNorm();
    if (best < 0 || d < bestDistance) {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

int AttractorView::currentCell() const {
  const int active = document_->activeVariation();
  if (active < 0) return -1;
  const auto& order = document_->variation(active).variation.order;
  return order.empty() ? -1 : order[std::clamp<std::size_t>(frame_, 0, order.size() - 1)];
}

namespace {
QPainterPath polyline(std::size_t count, const std::function<QPointF(std::size_t)>& toPoint) {
  QPainterPath path;
  for (std::size_t i = 0; i < count; ++i) {
    const QPointF w = toPoint(i);
    if (i == 0)
      path.moveTo(w);
    else
      path.lineTo(w);
  }
  return path;
}
}  // namespace

void AttractorView::paintBackdrop(QPainter& p) const {
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(24, 26, 32));
  const int active = document_->activeVariation();
  if (active < 0) {
    p.setPen(QColor(160, 160, 170));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("The attractor appears here once a variation is generated."));
    return;
  }
  const GeneratedVariation& g = document_->variation(active);
  if (!threeD_) {
    // Voronoi cells: faint outlines, all in one path (one stroke, not one call per cell).
    QPainterPath outlines;
    for (const Polygon2& cell : cells_) {
      if (cell.empty()) continue;
      QPolygonF poly;
      for (const auto& v : cell) poly << toWidget(v);
      outlines.addPolygon(poly);
      outlines.closeSubpath();
    }
    p.setPen(QPen(QColor(70, 76, 90), 0.7));
    p.setBrush(Qt::NoBrush);
    p.drawPath(outlines);
    p.setPen(QPen(kReference, 1.4));
    p.drawPath(
        polyline(reference2d_.size(), [this](std::size_t i) { return toWidget(reference2d_[i]); }));
    // Translucent, so the reference shows through where the two run together.
    p.setPen(QPen(QColor(kVariation.red(), kVariation.green(), kVariation.blue(), 150), 1.0));
    p.drawPath(polyline(trajectory2d_.size(),
                        [this](std::size_t i) { return toWidget(trajectory2d_[i]); }));
  } else {
    // 3D: axes, then both trajectories projected through the drag rotation.
    p.setPen(QPen(QColor(80, 86, 100), 1));
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                     Eigen::Vector3d::UnitZ()};
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector2d o = view3d(centre3d_);
      const Eigen::Vector2d e = view3d(centre3d_ + axes[a] * radius3d_ * 0.6);
      p.drawLine(QPointF(o.x(), o.y()), QPointF(e.x(), e.y()));
      p.drawText(QPointF(e.x() + 3, e.y() - 3), names[a]);
    }
    auto at = [this](const std::vector<Eigen::Vector3d>& pts) {
      return [this, &pts](std::size_t i) {
        const auto v = view3d(pts[i]);
        return QPointF(v.x(), v.y());
      };
    };
    p.setPen(QPen(kReference, 1.2));
    p.drawPath(polyline(g.reference.size(), at(g.reference)));
    p.setPen(QPen(kVariation, 1.2));
    p.drawPath(polyline(g.trajectory.size(), at(g.trajectory)));
  }
  // Legend.
  p.setPen(Qt::NoPen);
  const QString plane =
      threeD_ ? tr("3D (drag to rotate)")
              : tr("%1 plane, Voronoi cells")
                    .arg(QString::fromUtf8(projectionName(projection_).data()).toUpper());
  p.setBrush(kReference);
  p.drawRect(QRectF(10, 10, 14, 4));
  p.setBrush(kVariation);
  p.drawRect(QRectF(10, 26, 14, 4));
  p.setPen(QColor(220, 220, 225));
  p.drawText(QPointF(30, 16), tr("reference (source postures)"));
  p.drawText(QPointF(30, 32), tr("variation trajectory"));
  p.drawText(QPointF(10, 48), plane);
}

void AttractorView::paintEvent(QPaintEvent*) {
  const qreal ratio = devicePixelRatioF();
  if (backdrop_.isNull() || backdrop_.size() != size() * ratio) {
    backdrop_ = QPixmap(size() * ratio);
    backdrop_.setDevicePixelRatio(ratio);
    QPainter b(&backdrop_);
    paintBackdrop(b);
  }
  QPainter p(this);
  p.drawPixmap(0, 0, backdrop_);
  const int active = document_->activeVariation();
  if (active < 0) return;
  p.setRenderHint(QPainter::Antialiasing);
  const GeneratedVariation& g = document_->variation(active);
  const int cell = currentCell();
  const int sample = std::clamp(frame_, 0, static_cast<int>(g.trajectory.size()) - 1);
  if (!threeD_) {
    // The clicked cell outlined, the current one filled, over the faint outlines.
    const auto drawCell = [&](int i, const QColor& fill, const QColor& edge) {
      if (i < 0 || i >= static_cast<int>(cells_.size()) || cells_[i].empty()) return;
      QPolygonF poly;
      for (const auto& v : cells_[i]) poly << toWidget(v);
      p.setBrush(fill);
      p.setPen(QPen(edge, 1.5));
      p.drawPolygon(poly);
    };
    if (clickedCell_ != cell)
      drawCell(clickedCell_, QColor(120, 200, 255, 90), QColor(160, 220, 255));
    drawCell(cell, QColor(255, 210, 80, 150), QColor(255, 220, 120));
    // Markers: the variation sample now and the reference point of the posture it plays.
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(kVariation);
    p.drawEllipse(toWidget(trajectory2d_[sample]), 5, 5);
    if (cell >= 0) {
      p.setBrush(kReference);
      p.drawEllipse(toWidget(reference2d_[cell]), 5, 5);
      // The current cell can be a sliver: a ring marks where it is.
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(QColor(255, 220, 120), 2));
      p.drawEllipse(toWidget(reference2d_[cell]), 11, 11);
    }
  } else {
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(kVariation);
    const auto s = view3d(g.trajectory[sample]);
    p.drawEllipse(QPointF(s.x(), s.y()), 5, 5);
    if (cell >= 0) {
      p.setBrush(kReference);
      const auto r = view3d(g.reference[cell]);
      p.drawEllipse(QPointF(r.x(), r.y()), 5, 5);
    }
  }
  p.setPen(QColor(220, 220, 225));
  p.drawText(QRectF(0, height() - 20, width() - 10, 18), Qt::AlignRight,
             tr("frame %1 plays source posture %2").arg(frame_).arg(cell));
}

void AttractorView::mousePressEvent(QMouseEvent* event) {
  dragStart_ = event->position();
  const int c = cellAt(event->position());
  if (c >= 0) {
    clickedCell_ = c;
    update();
    emit cellClicked(c);
  }
}

void AttractorView::mouseMoveEvent(QMouseEvent* event) {
  if (!threeD_ || !(event->buttons() & Qt::LeftButton)) return;
  const QPointF d = event->position() - dragStart_;
  dragStart_ = event->position();
  yaw_ += d.x() * 0.01;
  pitch_ = std::clamp(pitch_ + d.y() * 0.01, -1.5, 1.5);
  invalidateBackdrop();
}

}  // namespace chaoreo
