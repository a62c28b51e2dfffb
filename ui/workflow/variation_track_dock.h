#pragma once
// The variation track dock, under the timeline: the VariationTrack (transitions coloured by
// score, fills as their own segments) and the buttons of the smoothing step: Select jarring,
// Smooth, Accept, Reject.

#include <QDockWidget>

namespace chaoreo {

class Document;
class VariationTrack;
class WorkflowController;

class VariationTrackDock : public QDockWidget {
  Q_OBJECT

 public:
  VariationTrackDock(Document* document, WorkflowController* controller, QWidget* parent = nullptr);

  VariationTrack* track() { return track_; }

 private:
  VariationTrack* track_;
};

}  // namespace chaoreo
