#include "ui/audio/decoded_sound_track.h"

#include <QCoreApplication>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include "core/audio/audio_decoder.h"
#include "ui/document/document.h"

namespace chaoreo {

DecodedSoundTrack::DecodedSoundTrack(Document* document, QObject* parent)
    : QObject(parent), document_(document) {
  connect(document_, &Document::soundTrackChanged, this, &DecodedSoundTrack::trackChanged);
}

void DecodedSoundTrack::trackChanged() {
  const SoundTrack* track = document_->soundTrack();
  const std::filesystem::path path = track ? track->saved.path : std::filesystem::path();
  if (path == path_) return;  // moved or retimed: the same samples
  path_ = path;
  audio_.reset();
  decoding_ = false;
  ++generation_;
}

void DecodedSoundTrack::request() {
  trackChanged();
  if (audio_ || decoding_ || path_.empty()) return;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path_, error)) return;
  decoding_ = true;
  const int generation = generation_;
  using Result = std::shared_ptr<const DecodedAudio>;
  auto* watcher = new QFutureWatcher<Result>(this);
  connect(watcher, &QFutureWatcher<Result>::finished, this, [this, watcher, generation] {
    const Result result = watcher->result();
    watcher->deleteLater();
    if (generation != generation_) return;
    decoding_ = false;
    audio_ = result;
    if (audio_) emit decoded();
  });
  watcher->setFuture(QtConcurrent::run([file = path_]() -> Result {
    try {
      return std::make_shared<const DecodedAudio>(decodeAudioFile(file));
    } catch (const std::exception&) {
      return nullptr;  // the waveform's decode reports the error (SoundTrackLoader)
    }
  }));
}

void DecodedSoundTrack::waitUntilDecoded() {
  while (decoding_) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
}

}  // namespace chaoreo
