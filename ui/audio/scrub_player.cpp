#include "ui/audio/scrub_player.h"

#include <QAudioFormat>
#include <QAudioSink>
#include <QMediaDevices>

#include "ui/audio/decoded_sound_track.h"
#include "ui/document/document.h"

namespace chaoreo {

ScrubPlayer::ScrubPlayer(Document* document, QObject* parent)
    : QObject(parent), document_(document), decoded_(new DecodedSoundTrack(document, this)) {
  wall_.start();
}

ScrubPlayer::~ScrubPlayer() = default;

void ScrubPlayer::beginDrag() {
  // Asked on the first drag, not at start-up (an editor that never scrubs never talks to the
  // sound system), and once: playback does not watch devices come and go either.
  if (!deviceChecked_ && document_->soundTrack()) {
    deviceChecked_ = true;
    if (!play && !QMediaDevices::audioOutputs().isEmpty()) {
      play = [this](std::vector<float> samples, int sampleRate, double) {
        playOnDevice(samples, sampleRate);
      };
    }
  }
  dragging_ = true;
  throttle_.reset();
  if (play && document_->soundTrack()) decoded_->request();
}

void ScrubPlayer::dragTo(int frame) {
  const SoundTrack* track = document_->soundTrack();
  if (!dragging_ || !play || !track) return;
  const auto audio = decoded_->audio();
  if (!audio) return;  // still decoding: silent until the song is there
  const double soundSeconds = frame * document_->frameTime() + track->saved.offsetSeconds;
  const auto at = throttle_.moved(static_cast<double>(wall_.nsecsElapsed()) * 1e-9, soundSeconds);
  if (!at) return;
  std::vector<float> snippet = scrubSnippet(audio->samples, audio->sampleRate, *at);
  if (!snippet.empty()) play(std::move(snippet), audio->sampleRate, *at);
}

void ScrubPlayer::endDrag() {
  dragging_ = false;
}

void ScrubPlayer::playOnDevice(const std::vector<float>& samples, int sampleRate) {
  if (!sink_ || sinkRate_ != sampleRate) {
    delete sink_;
    QAudioFormat format;
    format.setSampleRate(sampleRate);
    format.setChannelCount(1);
    format.setSampleFormat(QAudioFormat::Float);
    sink_ = new QAudioSink(QMediaDevices::defaultAudioOutput(), format, this);
    sinkRate_ = sampleRate;
    sinkInput_ = sink_->start();  // push mode: each snippet is written when it is due
  }
  if (!sinkInput_) return;
  sinkInput_->write(reinterpret_cast<const char*>(samples.data()),
                    static_cast<qint64>(samples.size() * sizeof(float)));
}

}  // namespace chaoreo
