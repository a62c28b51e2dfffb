#pragma once
// The variation track dock, under the timeline: the buttons of the smoothing step (Select
// jarring, Smooth, Accept, Reject, Snap to Beats) and the legend of the tick colours in a row,
// and under them the VariationTrack (transitions coloured by score, fills as their own
// segments). Snap to Beats is also on the track's context menu.

#include <QDockWidget>

class QLabel;

namespace chaoreo {

class Document;
class VariationTrack;
class WorkflowController;

class VariationTrackDock : public QDockWidget {
  Q_OBJECT

 public:
  VariationTrackDock(Document* document, WorkflowController* controller, QWidget* parent = nullptr);

  VariationTrack* track() { return track_; }
  QLabel* legend() { return legend_; }
  // Moves the selected transitions onto the sound track's beats (transition_beat_snap.h).
  QAction* snapToBeats() { return snapToBeats_; }

 private:
  void updateSnapToBeats();

  Document* document_;
  WorkflowController* controller_;
  VariationTrack* track_;
  QAction* snapToBeats_;
  QLabel* legend_;
};

}  // namespace chaoreo
