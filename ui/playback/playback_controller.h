#pragma once
// Plays the active clip at its own frame rate times a speed factor, whatever the render
// speed: the frame shown is the one due at the clock's time (playback_clock.h: the wall
// clock, or the sound card's position while a sound track plays), so a slow viewer drops
// frames instead of slowing the dance down, and picture and sound never drift. Loops over the
// document's in/out range (the clock restarts at the in point), or stops at its out point.

#include <QObject>
#include <QTimer>

#include "ui/document/document.h"
#include "ui/playback/playback_clock.h"

namespace chaoreo {

class PlaybackController : public QObject {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.25;
  static constexpr double kMaxSpeed = 2.0;

  explicit PlaybackController(Document* document, QObject* parent = nullptr);

  bool isPlaying() const { return timer_.isActive(); }
  double speed() const { return speed_; }
  bool loops() const { return loop_; }
  // The playhead's dance time: the clock's while playing, the current frame's otherwise.
  double playheadSeconds() const;
  // The clock playback follows; null restores the wall clock. Not owned; must outlive this.
  void setClock(PlaybackClock* clock);
  // Reads the clock and shows the frame due (the 60 Hz timer calls it; so can tests).
  void advance();

 public slots:
  void play();
  void pause();
  void togglePlay();
  // Clamped to [kMinSpeed, kMaxSpeed].
  void setSpeed(double speed);
  void setLoop(bool loop);
  void stepForward();
  void stepBackward();
  void goToStart();  // the in point
  void goToEnd();    // the out point

 signals:
  void playingChanged(bool playing);
  void speedChanged(double speed);
  void loopChanged(bool loop);

 private:
  void anchor();  // restart the clock from the current frame
  void onFrameChanged(int frame);

  Document* document_;
  QTimer timer_;
  TimerClock wallClock_;
  PlaybackClock* clock_ = &wallClock_;
  int lastSetFrame_ = -1;
  double speed_ = 1.0;
  bool loop_ = true;
};

}  // namespace chaoreo
