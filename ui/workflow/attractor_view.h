#pragma once
// The attractor view: the active variation's reference trajectory (one point per source
// posture) and variation trajectory, either in 2D on the chosen projection plane with the
// Voronoi cells of the reference points (the region that maps to each posture), or in 3D,
// rotatable by dragging. The current frame's variation sample and its cell are highlighted;
// clicking a cell (2D) emits the source posture it stands for.

#include <QPixmap>
#include <QWidget>
#include <vector>

#include "core/chaos/polygon.h"
#include "core/chaos/projection.h"

namespace chaoreo {

class Document;

class AttractorView : public QWidget {
  Q_OBJECT

 public:
  explicit AttractorView(Document* document, QWidget* parent = nullptr);

  void setCurrentFrame(int frame);  // output frame of the active variation
  void setProjection(Projection projection);
  Projection projection() const { return projection_; }
  void setThreeD(bool threeD);
  bool threeD() const { return threeD_; }
  // The cell (source posture) under widget position `pos` in 2D, -1 outside or in 3D.
  int cellAt(const QPointF& pos) const;
  // The cell highlighted for the current frame, -1 when no variation is active.
  int currentCell() const;
  QSize sizeHint() const override { return {420, 380}; }

 signals:
  void cellClicked(int sourceFrame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void rebuild();
  // What stays while the playhead moves (cells, both trajectories, the legend) is drawn once
  // into backdrop_, the moving marks over it on every paint: a 9000-posture variation's cells
  // and curves took 60-160 ms to draw, and every frame change repainted them all.
  void paintBackdrop(QPainter& p) const;
  void invalidateBackdrop();
  QPointF toWidget(const Eigen::Vector2d& p) const;
  Eigen::Vector2d fromWidget(const QPointF& p) const;
  Eigen::Vector2d view3d(const Eigen::Vector3d& p) const;

  Document* document_;
  Projection projection_ = Projection::XY;
  bool threeD_ = false;
  int frame_ = 0;
  double yaw_ = 0.6;
  double pitch_ = 0.45;
  QPointF dragStart_;
  // Cached for the active variation.
  std::vector<Eigen::Vector2d> reference2d_;
  std::vector<Eigen::Vector2d> trajectory2d_;
  std::vector<Polygon2> cells_;
  Box2 box_;
  Eigen::Vector3d centre3d_ = Eigen::Vector3d::Zero();
  double radius3d_ = 1.0;
  int clickedCell_ = -1;
  QPixmap backdrop_;  // null when stale
};

}  // namespace chaoreo
