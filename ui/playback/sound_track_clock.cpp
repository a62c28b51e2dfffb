#include "ui/playback/sound_track_clock.h"

#include <QAudioDevice>
#include <QAudioOutput>
#include <QAudioSink>
#include <QMediaDevices>
#include <QMediaPlayer>
#include <QUrl>
#include <algorithm>

#include "ui/audio/decoded_sound_track.h"
#include "ui/audio/stretched_sound_stream.h"
#include "ui/document/document.h"

namespace chaoreo {
namespace {
// Longest stretch the wall clock fills in between two position reports of the player.
constexpr double kMaxInterpolation = 0.05;
}  // namespace

SoundTrackClock::SoundTrackClock(Document* document, QObject* parent)
    : QObject(parent), document_(document), decoded_(new DecodedSoundTrack(document, this)) {
  connect(document_, &Document::soundTrackChanged, this, &SoundTrackClock::loadSource);
}

SoundTrackClock::~SoundTrackClock() = default;

bool SoundTrackClock::hasAudioDevice() const {
  if (!deviceChecked_) {
    hasDevice_ = !QMediaDevices::audioOutputs().isEmpty();
    deviceChecked_ = true;
  }
  return hasDevice_;
}

void SoundTrackClock::loadSource() {
  const SoundTrack* track = document_->soundTrack();
  const std::filesystem::path path = track ? track->saved.path : std::filesystem::path();
  if (path == source_) return;
  source_ = path;
  if (!player_ || path.empty()) {
    if (player_) player_->setSource({});
    return;
  }
  player_->setSource(QUrl::fromLocalFile(QString::fromStdString(path.string())));
}

bool SoundTrackClock::startStretched(double soundSeconds, double speed) {
  decoded_->request();  // in the background; this start plays on the player meanwhile
  const auto audio = decoded_->audio();
  if (!audio) return false;
  stretched_ = new StretchedSoundStream(audio, soundSeconds, speed, this);
  sink_ = new QAudioSink(QMediaDevices::defaultAudioOutput(), stretched_->format(), this);
  sink_->start(stretched_);
  return true;
}

void SoundTrackClock::stopStretched() {
  if (sink_) sink_->stop();
  delete sink_;
  delete stretched_;
  sink_ = nullptr;
  stretched_ = nullptr;
}

void SoundTrackClock::start(double seconds, double speed) {
  stopStretched();
  speed_ = speed;
  wall_.start(seconds, speed);
  followsSound_ = false;
  const SoundTrack* track = document_->soundTrack();
  if (!track) {
    if (player_) player_->pause();
    return;
  }
  if (!hasAudioDevice()) {
    if (!saidNoDevice_) {
      saidNoDevice_ = true;
      emit statusMessage(tr("No audio output device: playing without sound, on the timer clock"));
    }
    return;
  }
  if (!player_) {
    // Made on first use: an editor that never plays music never opens the audio device.
    player_ = new QMediaPlayer(this);
    output_ = new QAudioOutput(this);
    player_->setAudioOutput(output_);
    connect(player_, &QMediaPlayer::errorOccurred, this,
            [this](QMediaPlayer::Error, const QString& message) {
              emit statusMessage(tr("Sound track cannot play (%1): timer clock").arg(message));
              followsSound_ = false;
            });
    source_.clear();
    loadSource();
  }
  offset_ = track->saved.offsetSeconds;
  const double soundSeconds = seconds + offset_;
  const double duration = track->saved.durationSeconds;
  if (soundSeconds < 0.0 || (duration > 0.0 && soundSeconds >= duration) ||
      player_->error() != QMediaPlayer::NoError) {
    player_->pause();
    return;  // the dance plays where the music is silent: the wall clock carries it
  }
  if (speed != 1.0 && startStretched(soundSeconds, speed)) {
    player_->pause();
    followsSound_ = true;
    return;
  }
  if (speed != 1.0 && !saidPitchMoves_) {
    saidPitchMoves_ = true;
    emit statusMessage(tr("Preparing the music for %1x with its pitch kept; until then its "
                          "pitch moves with the speed")
                           .arg(speed));
  }
  player_->setPlaybackRate(speed);
  player_->setPosition(static_cast<qint64>(soundSeconds * 1000.0));
  player_->play();
  lastPosition_ = -1.0;
  followsSound_ = true;
}

void SoundTrackClock::stop() {
  wall_.stop();
  stopStretched();
  if (player_) player_->pause();
  followsSound_ = false;
}

double SoundTrackClock::seconds() const {
  if (followsSound_ && stretched_ && sink_->state() != QAudio::StoppedState)
    return stretched_->soundSecondsAtProcessed(sink_->processedUSecs()) - offset_;
  if (!followsSound_ || player_->playbackState() != QMediaPlayer::PlayingState)
    return wall_.seconds();
  const double position = static_cast<double>(player_->position()) / 1000.0;
  if (position != lastPosition_) {
    lastPosition_ = position;
    sinceReport_.start();
  }
  const double filled =
      std::min(static_cast<double>(sinceReport_.nsecsElapsed()) * 1e-9 * speed_, kMaxInterpolation);
  return lastPosition_ + filled - offset_;
}

}  // namespace chaoreo
