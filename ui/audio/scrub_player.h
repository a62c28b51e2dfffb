#pragma once
// Short audible snippets of the music while the playhead is dragged (core/audio/scrub_snippet.h):
// the timeline's ruler calls beginDrag/dragTo/endDrag. The first drag decodes the song in the
// background (DecodedSoundTrack); until it is there, drags are silent. Snippets go to an audio
// output (a QAudioSink fed by push) when the system has one; with none, nothing is decoded
// and nothing plays. `play` replaces the output (tests listen to what would be heard).
// The device is looked for on the first drag with a sound track.

#include <QElapsedTimer>
#include <QObject>
#include <functional>
#include <memory>
#include <vector>

#include "core/audio/scrub_snippet.h"

class QAudioSink;
class QIODevice;

namespace chaoreo {

class DecodedSoundTrack;
class Document;

class ScrubPlayer : public QObject {
  Q_OBJECT

 public:
  explicit ScrubPlayer(Document* document, QObject* parent = nullptr);
  ~ScrubPlayer() override;

  void beginDrag();
  // The playhead is at `frame` of the shown clip while dragging.
  void dragTo(int frame);
  void endDrag();

  // Where a snippet goes: mono float samples at `sampleRate`, of sound time `soundSeconds`.
  // Set to an audio output when the system has one; tests replace it. Null: scrubbing is
  // silent and nothing is decoded.
  std::function<void(std::vector<float> samples, int sampleRate, double soundSeconds)> play;
  DecodedSoundTrack* decoded() const { return decoded_; }

 private:
  void playOnDevice(const std::vector<float>& samples, int sampleRate);

  Document* document_;
  DecodedSoundTrack* decoded_;
  ScrubThrottle throttle_;
  QElapsedTimer wall_;
  bool dragging_ = false;
  bool deviceChecked_ = false;
  QAudioSink* sink_ = nullptr;
  QIODevice* sinkInput_ = nullptr;
  int sinkRate_ = 0;
};

}  // namespace chaoreo
