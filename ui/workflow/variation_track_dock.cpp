#include "ui/workflow/variation_track_dock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

#include "ui/document/document.h"
#include "ui/workflow/smoothing_controls.h"
#include "ui/workflow/transition_beat_snap.h"
#include "ui/workflow/variation_track.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

VariationTrackDock::VariationTrackDock(Document* document, WorkflowController* controller,
                                       QWidget* parent)
    : QDockWidget(tr("Variation Track"), parent), document_(document), controller_(controller) {
  setObjectName("VariationTrackDock");
  auto* body = new QWidget(this);
  auto* column = new QVBoxLayout(body);
  column->setContentsMargins(4, 2, 4, 2);
  column->setSpacing(2);
  // The smoothing step's buttons in a row above the track, so the track spans the dock's
  // width as the ruler above spans the timeline's: a frame has one x in both.
  auto* row = new QHBoxLayout;
  row->setSpacing(2);
  const WorkflowActions& a = controller->actions();
  snapToBeats_ = new QAction(tr("Snap to Beats"), this);
  snapToBeats_->setObjectName("SnapTransitionsToBeats");
  snapToBeats_->setToolTip(
      tr("Move the selected transitions to the nearest beat of the sound track (at most one "
         "beat; never into a fill or onto the next transition)"));
  connect(snapToBeats_, &QAction::triggered, this, [this] {
    TransitionBeatSnap snap = snapSelectedTransitionsToBeats(*document_);
    if (snap.command) document_->undoStack()->push(snap.command.release());
    emit controller_->statusMessage(snap.summary);
  });
  for (QAction* action : {a.selectJarring, a.smooth, a.acceptFills, a.rejectFills, snapToBeats_}) {
    auto* button = new QToolButton(body);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    row->addWidget(button);
    // What Smooth fills with sits next to it, before Accept and Reject.
    if (action == a.smooth) {
      auto* controls = new SmoothingControls(document, body);
      controls->setObjectName("SmoothingControls");
      row->addWidget(controls);
    }
  }
  row->addSpacing(12);
  legend_ = new QLabel(body);
  legend_->setObjectName("VariationTrackLegend");
  legend_->setTextFormat(Qt::RichText);
  legend_->setToolTip(
      tr("Tick colours: a transition's jump score against the jarring threshold; grey once an "
         "accepted fill smooths it. Thick ticks are jarring."));
  // Cut at the right rather than widen the window.
  legend_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  row->addWidget(legend_, 1);
  column->addLayout(row);
  track_ = new VariationTrack(document, body);
  track_->setObjectName("VariationTrack");
  track_->addAction(snapToBeats_);
  track_->setContextMenuPolicy(Qt::ActionsContextMenu);
  column->addWidget(track_, 1);
  setWidget(body);

  auto showLegend = [document, this] {
    const int active = document->activeVariation();
    legend_->setText(VariationTrack::legendText(
        active >= 0 ? document->variation(active).variation.parameters.jarringThreshold
                    : document->variationParameters().jarringThreshold));
  };
  showLegend();
  connect(document, &Document::activeVariationChanged, this, showLegend);
  connect(document, &Document::variationChanged, this, showLegend);
  connect(document, &Document::variationParametersChanged, this, showLegend);
  updateSnapToBeats();
  connect(document, &Document::activeVariationChanged, this,
          &VariationTrackDock::updateSnapToBeats);
  connect(document, &Document::selectionChanged, this, &VariationTrackDock::updateSnapToBeats);
  connect(document, &Document::soundTrackChanged, this, &VariationTrackDock::updateSnapToBeats);

  auto follow = [document, this] {
    if (document->activeClipIndex() == document->shownVariationClip()) {
      track_->setCurrentFrame(document->currentFrame());
    }
  };
  connect(document, &Document::currentFrameChanged, this, follow);
  connect(document, &Document::activeClipChanged, this, follow);
  connect(track_, &VariationTrack::frameRequested, this, [document](int frame) {
    if (document->activeClipIndex() != document->shownVariationClip()) {
      document->setActiveClip(document->shownVariationClip());
    }
    document->setCurrentFrame(frame);
  });
}

void VariationTrackDock::updateSnapToBeats() {
  const SoundTrack* track = document_->soundTrack();
  snapToBeats_->setEnabled(document_->activeVariation() >= 0 && track &&
                           !track->saved.beats.empty() &&
                           !document_->selectedTransitions().empty());
}

}  // namespace chaoreo
