#pragma once
// The timeline strip: frame numbers and seconds, the in/out range, markers, the playhead and
// an optional row of dance counts. With a sound track the music's waveform sits under the
// ticks and the counts are its beats (counts 1-8 from the "1"); without one, "1 2 3 ... 8" at a
// typed tempo from the in point. Drag anywhere to scrub; drag the in/out handles to change the
// range, or a count "1" to slide the music against the dance (one undo step per drag);
// double-click a marker to name it; right-click for markers and in/out points (snapped to the
// nearest beat) and which beat is the "1".

#include <QWidget>
#include <functional>
#include <optional>

#include "ui/document/document.h"
#include "ui/timeline/ruler_labels.h"
#include "ui/timeline/sound_track_lane.h"

namespace chaoreo {

class ScrubPlayer;

class TimelineRuler : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineRuler(Document* document, QWidget* parent = nullptr);

  bool showsCounts() const { return showCounts_; }
  bool snapsToBeats() const { return snapToBeats_; }
  // `frame` moved to the nearest beat's frame when snapping is on and a beat is near.
  int snappedFrame(int frame) const;
  double tempo() const { return tempo_; }

  // Mapping between frames and x positions in this widget (used by tests to click a frame).
  double xForFrame(int frame) const;
  int frameAtX(double x) const;
  // The x of beat `beat`'s tick and a y inside the count row (tests drag the "1").
  double xForBeat(int beat) const;
  int countRowY() const { return height() - 6; }
  // The text the ruler draws, laid out so no two labels overlap and none is cut: frame
  // numbers and seconds under the major ticks, and the dance counts when shown.
  std::vector<RulerLabel> frameLabels() const;
  std::vector<RulerLabel> countLabels() const;
  // The flag a marker's name is drawn in (its left edge on the marker's frame), and the marker
  // under a point (its flag or its line), -1 none.
  QRectF markerFlag(int position) const;
  int markerAt(QPointF point) const;

  // Asks the user for a marker's name, given the current one; nullopt when cancelled. A
  // QInputDialog unless replaced (tests answer it).
  std::function<std::optional<QString>(const QString& title, const QString& current)> askMarkerName;
  // Asks for a new name of the marker at `position` and renames it (one undo step).
  void renameMarker(int position);

  // Where the missing sound track's file is now ("" cancelled): a file dialog unless replaced.
  std::function<QString(const QString& missing, const QString& folder)> askSoundTrackFile;
  // Tells the user how a relocation went (a message box for a refusal or a length mismatch,
  // a tooltip otherwise) unless replaced.
  std::function<void(bool relocated, const QString& message)> reportRelocation;
  // With the track's file missing: asks where it went and points the track there, its beats,
  // offset and "1" kept (one undo step; double-click the waveform row, or right-click).
  void findMissingSoundTrack();
  // The waveform row's rectangle (empty without a sound track).
  QRect waveArea() const;
  // Plays short snippets of the music while the playhead is dragged here.
  ScrubPlayer* scrubPlayer() const { return scrub_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  void setShowCounts(bool show);
  // Beats per minute, clamped to [40, 240].
  void setTempo(double bpm);
  void setSnapToBeats(bool snap) { snapToBeats_ = snap; }

 signals:
  void countsChanged(bool shown, double tempo);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  enum class Drag { None, Scrub, InPoint, OutPoint, CountOne };
  int markerNear(double x) const;
  // Frame-number labels that `playheadTab` would cover are left out: the tab shows the number.
  void paintTicks(QPainter& painter, const QRect& area, const QRectF& playheadTab);
  // Major-tick spacing in frames, and the tick row's rectangle.
  int labelStep() const;
  QRect tickArea() const;
  std::vector<CountTick> countTicks() const;
  QRectF playheadTab(const QFontMetrics& metrics) const;
  void paintCounts(QPainter& painter, const QRect& area);
  void paintMarkers(QPainter& painter, const QRect& area);
  void dragRangeTo(double x, bool open);
  void dragCountOneTo(double x, bool open);
  // Dance time to pixels (frame 0 at the left margin).
  TimelineScale scale() const;
  int waveHeight() const;

  Document* document_;
  Drag drag_ = Drag::None;
  bool showCounts_ = false;
  bool snapToBeats_ = true;
  double tempo_ = 120.0;
  int grabbedBeat_ = -1;  // the "1" being dragged
  ScrubPlayer* scrub_;
};

}  // namespace chaoreo
