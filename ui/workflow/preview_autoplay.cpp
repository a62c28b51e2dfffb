#include "ui/workflow/preview_autoplay.h"

#include <algorithm>
#include <cmath>

#include "ui/document/document.h"
#include "ui/playback/playback_controller.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

PreviewAutoplay::PreviewAutoplay(Document* document, WorkflowController* workflow,
                                 PlaybackController* playback, QObject* parent)
    : QObject(parent), document_(document), playback_(playback) {
  connect(workflow, &WorkflowController::smoothingFinished, this, [this](int found, int) {
    if (found > 0) playFirstPreview();
  });
}

int PreviewAutoplay::leadInFrame(const Document& document) {
  const std::vector<ProjectFill>& previews = document.previews();
  if (previews.empty()) return -1;
  int first = previews.front().begin;
  for (const ProjectFill& fill : previews) first = std::min(first, fill.begin);
  const double frameTime = document.frameTime() > 0.0 ? document.frameTime() : 1.0 / 30.0;
  const int lead = static_cast<int>(std::lround(kLeadInSeconds / frameTime));
  return std::clamp(first - lead, 0, std::max(document.frameCount() - 1, 0));
}

void PreviewAutoplay::playFirstPreview() {
  if (playback_->isPlaying()) return;
  // The previews are drawn on the shown variation: show it if another clip is up.
  const int shown = document_->shownVariationClip();
  if (shown >= 0 && document_->activeClipIndex() != shown) document_->setActiveClip(shown);
  const int frame = leadInFrame(*document_);
  if (frame < 0) return;
  document_->setCurrentFrame(frame);
  playback_->play();
}

}  // namespace chaoreo
