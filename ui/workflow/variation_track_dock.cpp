#include "ui/workflow/variation_track_dock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

#include "ui/document/document.h"
#include "ui/workflow/variation_track.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

VariationTrackDock::VariationTrackDock(Document* document, WorkflowController* controller,
                                       QWidget* parent)
    : QDockWidget(tr("Variation Track"), parent) {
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
  for (QAction* action : {a.selectJarring, a.smooth, a.acceptFills, a.rejectFills}) {
    auto* button = new QToolButton(body);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    row->addWidget(button);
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

}  // namespace chaoreo
