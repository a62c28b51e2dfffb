#pragma once
// The variation track dock, under the timeline: the buttons of the smoothing step (Select
// jarring, Smooth, Accept, Reject) and the legend of the tick colours in a row, and under them
// the VariationTrack (transitions coloured by score, fills as their own segments).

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

 private:
  VariationTrack* track_;
  QLabel* legend_;
};

}  // namespace chaoreo
