#pragma once
// The variation's track under the timeline: the output frames as a bar, each coherent run of
// source frames shaded, every abrupt transition a tick coloured by its score (green = mild,
// through amber, red = jarring), accepted fills as their own teal segments, a previewed fill
// hatched, and the playhead. Click selects a transition, shift-click adds or removes one;
// clicking elsewhere moves the playhead. A tick's tooltip gives its frames and score.
//
// Frames sit at the x of the same frame on the timeline's ruler: the track takes the ruler's
// first- and last-frame positions (through global coordinates, so the two docks' margins and
// scroll bars do not matter) whenever the ruler is shown above it in the same window.

#include <QPointer>
#include <QWidget>
#include <utility>

namespace chaoreo {

class Document;
class TimelineRuler;
struct ProjectTransition;

class VariationTrack : public QWidget {
  Q_OBJECT

 public:
  explicit VariationTrack(Document* document, QWidget* parent = nullptr);

  void setCurrentFrame(int frame);
  // The ruler whose frame positions the track shares; null: the track's own margins.
  void setRuler(TimelineRuler* ruler);
  QSize sizeHint() const override { return {600, 64}; }

  // The x of output frame `frame`, the frame under x, and the transition nearest x (within a
  // few pixels; -1 none).
  double xOfFrame(int frame) const;
  int frameAtX(double x) const;
  int transitionNear(double x) const;
  // What a tick's tooltip says of the active variation's transition at output frame `index`
  // ("Transition 811→812 · jump 0.41 (jarring ≥ 0.25) · unsmoothed"), empty if none is there.
  QString transitionToolTip(int index) const;
  // Colour of a transition scored `score` against the jarring threshold.
  static QColor scoreColour(double score, double threshold);
  // Colours of the other marks, shared by the painting and the legend.
  static QColor smoothedColour();
  static QColor fillColour();
  static QColor previewColour();
  // The legend of the colours above (rich text, one coloured swatch per entry).
  static QString legendText(double threshold);

 signals:
  void frameRequested(int frame);

 protected:
  bool event(QEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  int frameCount() const;
  // x of the first and of the last output frame in this widget.
  std::pair<double, double> frameSpan() const;

  Document* document_;
  QPointer<TimelineRuler> ruler_;
  int frame_ = 0;
};

}  // namespace chaoreo
