#pragma once
// When Smooth finds fills, the editor shows the first one playing: the playhead goes to a
// moment before it and playback starts (issue 18: "the preview does not play itself"), so the
// dancer judges the fill in motion without hunting for it on the track. A playback already
// running is left alone, and so is a smoothing that found nothing.

#include <QObject>

namespace chaoreo {

class Document;
class PlaybackController;
class WorkflowController;

class PreviewAutoplay : public QObject {
  Q_OBJECT

 public:
  // How much of the dance before the fill plays first: enough to see the motion that leads in.
  static constexpr double kLeadInSeconds = 1.0;

  PreviewAutoplay(Document* document, WorkflowController* workflow, PlaybackController* playback,
                  QObject* parent = nullptr);

  // Where playback starts for the document's current previews: kLeadInSeconds before the
  // first, clamped to the clip; -1 with no previews.
  static int leadInFrame(const Document& document);

 private:
  void playFirstPreview();

  Document* document_;
  PlaybackController* playback_;
};

}  // namespace chaoreo
