#include "ui/playback/playback_controller.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {

PlaybackController::PlaybackController(Document* document, QObject* parent)
    : QObject(parent), document_(document) {
  // 60 Hz ticks: the tick only decides which frame is due, it does not pace the motion.
  timer_.setInterval(16);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &PlaybackController::tick);
  connect(document_, &Document::currentFrameChanged, this, &PlaybackController::onFrameChanged);
  connect(document_, &Document::activeClipChanged, this, [this] { anchor(); });
}

void PlaybackController::play() {
  if (isPlaying() || document_->frameCount() == 0) return;
  const FrameRange range = document_->playRange();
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
  emit playingChanged(false);
}

void PlaybackController::togglePlay() {
  isPlaying() ? pause() : play();
}

void PlaybackController::setSpeed(double speed) {
  speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (speed == speed_) return;
  anchor();
  speed_ = speed;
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

void PlaybackController::anchor() {
  anchorFrame_ = document_->currentFrame();
  clock_.start();
}

void PlaybackController::onFrameChanged(int frame) {
  // Someone else moved the playhead (a scrub while playing): continue from there.
  if (frame != lastSetFrame_ && isPlaying()) anchor();
}

void PlaybackController::tick() {
  const FrameRange range = document_->playRange();
  const double seconds = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  const long long advanced =
      static_cast<long long>(std::floor(seconds * speed_ / document_->frameTime()));
  long long frame = anchorFrame_ + advanced;
  if (frame > range.out) {
    if (loop_) {
      frame = range.in + (frame - range.in) % range.length();
    } else {
      frame = range.out;
      lastSetFrame_ = static_cast<int>(frame);
      document_->setCurrentFrame(lastSetFrame_);
      pause();
      return;
    }
  }
  lastSetFrame_ = static_cast<int>(frame);
  document_->setCurrentFrame(lastSetFrame_);
}

}  // namespace chaoreo
