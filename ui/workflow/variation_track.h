#pragma once
// The variation's track under the timeline: the output frames as a bar, each coherent run of
// source frames shaded, every abrupt transition a tick coloured by its score (green = mild,
// through amber, red = jarring), accepted fills as their own teal segments, a previewed fill
// hatched, and the playhead. Click selects a transition, shift-click adds or removes one;
// clicking elsewhere moves the playhead.

#include <QWidget>

namespace chaoreo {

class Document;

class VariationTrack : public QWidget {
  Q_OBJECT

 public:
  explicit VariationTrack(Document* document, QWidget* parent = nullptr);

  void setCurrentFrame(int frame);
  QSize sizeHint() const override { return {600, 64}; }

  // The x of output frame `frame` and the transition nearest x (within a few pixels), -1 none.
  double xOfFrame(int frame) const;
  int transitionNear(double x) const;
  // Colour of a transition scored `score` against the jarring threshold.
  static QColor scoreColour(double score, double threshold);

 signals:
  void frameRequested(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  int frameCount() const;
  Document* document_;
  int frame_ = 0;
};

}  // namespace chaoreo
