#pragma once
// The timeline strip: frame numbers and seconds, the in/out range, markers, the playhead and
// an optional row of dance counts ("1 2 3 4 5 6 7 8" at a tempo, starting at the in point).
// Drag anywhere to scrub; drag the in/out handles to change the range (one undo step per
// drag); right-click for markers and range.

#include <QWidget>

#include "ui/document/document.h"

namespace chaoreo {

class TimelineRuler : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineRuler(Document* document, QWidget* parent = nullptr);

  bool showsCounts() const { return showCounts_; }
  double tempo() const { return tempo_; }

  // Mapping between frames and x positions in this widget (used by tests to click a frame).
  double xForFrame(int frame) const;
  int frameAtX(double x) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  void setShowCounts(bool show);
  // Beats per minute, clamped to [40, 240].
  void setTempo(double bpm);

 signals:
  void countsChanged(bool shown, double tempo);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  enum class Drag { None, Scrub, InPoint, OutPoint };
  int markerNear(double x) const;
  // Frame-number labels that `playheadTab` would cover are left out: the tab shows the number.
  void paintTicks(QPainter& painter, const QRect& area, const QRectF& playheadTab);
  QRectF playheadTab(const QFontMetrics& metrics) const;
  void paintCounts(QPainter& painter, const QRect& area);
  void paintMarkers(QPainter& painter, const QRect& area);
  void dragRangeTo(double x, bool open);

  Document* document_;
  Drag drag_ = Drag::None;
  bool showCounts_ = false;
  double tempo_ = 120.0;
};

}  // namespace chaoreo
