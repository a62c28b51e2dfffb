#include "ui/workflow/attractor_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "ui/app/dock_body.h"
#include "ui/document/document.h"
#include "ui/workflow/attractor_view.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

AttractorDock::AttractorDock(Document* document, WorkflowController* controller, QWidget* parent)
    : QDockWidget(tr("Attractor"), parent) {
  QVBoxLayout* layout = makeDockBody(this, "AttractorDock");
  QWidget* body = layout->parentWidget();
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Plane"), body));
  plane_ = new QComboBox(body);
  plane_->addItem("xy", static_cast<int>(Projection::XY));
  plane_->addItem("xz", static_cast<int>(Projection::XZ));
  plane_->addItem("yz", static_cast<int>(Projection::YZ));
  bar->addWidget(plane_);
  threeD_ = new QCheckBox(tr("3D"), body);
  threeD_->setToolTip(tr("Both trajectories in 3D; drag to rotate"));
  bar->addWidget(threeD_);
  bar->addStretch();
  layout->addLayout(bar);
  view_ = new AttractorView(document, body);
  view_->setObjectName("AttractorView");
  layout->addWidget(view_, 1);

  connect(plane_, &QComboBox::currentIndexChanged, this,
          [this] { view_->setProjection(static_cast<Projection>(plane_->currentData().toInt())); });
  connect(threeD_, &QCheckBox::toggled, view_, &AttractorView::setThreeD);
  auto follow = [document, this] {
    if (document->activeClipIndex() == document->shownVariationClip()) {
      view_->setCurrentFrame(document->currentFrame());
    }
  };
  connect(document, &Document::currentFrameChanged, this, follow);
  connect(document, &Document::activeClipChanged, this, follow);
  connect(view_, &AttractorView::cellClicked, controller, &WorkflowController::showSourcePosture);
}

}  // namespace chaoreo
