#include "ui/workflow/variation_track_dock.h"

#include <QHBoxLayout>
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
  auto* layout = new QHBoxLayout(body);
  layout->setContentsMargins(4, 2, 4, 2);
  track_ = new VariationTrack(document, body);
  track_->setObjectName("VariationTrack");
  layout->addWidget(track_, 1);
  auto* buttons = new QVBoxLayout;
  buttons->setSpacing(2);
  const WorkflowActions& a = controller->actions();
  for (QAction* action : {a.selectJarring, a.smooth, a.acceptFills, a.rejectFills}) {
    auto* button = new QToolButton(body);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    buttons->addWidget(button);
  }
  layout->addLayout(buttons);
  setWidget(body);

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
