#include "ui/playback/playback_controller.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {

PlaybackController::PlaybackController(Document* document, QObject* parent)
    : QObject(parent), document_(document) {
  // 60 Hz ticks: the tick only decides which frame is due, it does not pace the motion.
  timer_.setInterval(16);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &PlaybackController::advance);
  connect(document_, &Document::currentFrameChanged, this, &PlaybackController::onFrameChanged);
  connect(document_, &Document::activeClipChanged, this, [this] {
    if (isPlaying()) anchor();
  });
}

void PlaybackController::play() {
  if (isPlaying() || document_->frameCount() == 0) return;
  const PlayRange range = document_->playRange();
  // Pressing play at the out point starts again from the in point, as every player does.
  if (document_->currentFrame() >= range.out || document_->currentFrame() < range.in) {
    document_->setCurrentFrame(range.in);
  }
  anchor();
  timer_.start();
  emit playingChanged(true);
}

void PlaybackController::pause() {
  if (!isPlaying()) return;
  timer_.stop();
  clock_->stop();
  emit playingChanged(false);
}

void PlaybackController::togglePlay() {
  isPlaying() ? pause() : play();
}

void PlaybackController::setSpeed(double speed) {
  speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (speed == speed_) return;
  speed_ = speed;
  if (isPlaying()) anchor();
  emit speedChanged(speed);
}

void PlaybackController::setLoop(bool loop) {
  if (loop == loop_) return;
  loop_ = loop;
  emit loopChanged(loop);
}

void PlaybackController::stepForward() {
  pause();
  document_->setCurrentFrame(document_->currentFrame() + 1);
}

void PlaybackController::stepBackward() {
  pause();
  document_->setCurrentFrame(document_->currentFrame() - 1);
}

void PlaybackController::goToStart() {
  document_->setCurrentFrame(document_->playRange().in);
}
void PlaybackController::goToEnd() {
  document_->setCurrentFrame(document_->playRange().out);
}

double PlaybackController::playheadSeconds() const {
  return isPlaying() ? clock_->seconds() : document_->currentFrame() * document_->frameTime();
}

void PlaybackController::setClock(PlaybackClock* clock) {
  if (!clock) clock = &wallClock_;
  if (clock == clock_) return;
  if (isPlaying()) clock_->stop();
  clock_ = clock;
  if (isPlaying()) anchor();
}

void PlaybackController::anchor() {
  clock_->start(document_->currentFrame() * document_->frameTime(), speed_);
}

void PlaybackController::onFrameChanged(int frame) {
  // Someone else moved the playhead (a scrub while playing): continue from there.
  if (frame != lastSetFrame_ && isPlaying()) anchor();
}

void PlaybackController::advance() {
  if (!isPlaying() || document_->frameCount() == 0) return;
  const PlayRange range = document_->playRange();
  const double frameTime = document_->frameTime();
  double seconds = clock_->seconds();
  // The frame whose time has come (a hair of tolerance: a clock started at frame f reads f).
  long long frame = static_cast<long long>(std::floor(seconds / frameTime + 1e-6));
  if (frame > range.out) {
    if (loop_) {
      // Back to the in point, keeping the time past the end, and the clock (the sound) with it.
      const double in = range.in * frameTime;
      seconds = in + std::fmod(seconds - in, range.length() * frameTime);
      frame = std::clamp(static_cast<long long>(std::floor(seconds / frameTime + 1e-6)),
                         static_cast<long long>(range.in), static_cast<long long>(range.out));
      clock_->start(seconds, speed_);
    } else {
      lastSetFrame_ = range.out;
      document_->setCurrentFrame(lastSetFrame_);
      pause();
      return;
    }
  }
  lastSetFrame_ = static_cast<int>(std::max<long long>(frame, 0));
  document_->setCurrentFrame(lastSetFrame_);
}

}  // namespace chaoreo
