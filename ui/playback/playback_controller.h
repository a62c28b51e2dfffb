#pragma once
// Plays the active clip at its own frame rate times a speed factor, whatever the render
// speed: the frame shown is computed from elapsed wall-clock time, so a slow viewer drops
// frames instead of slowing the dance down. Loops over the document's in/out range, or stops
// at its out point.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "ui/document/document.h"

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
  void tick();
  void anchor();  // restart the clock from the current frame
  void onFrameChanged(int frame);

  Document* document_;
  QTimer timer_;
  QElapsedTimer clock_;
  int anchorFrame_ = 0;
  int lastSetFrame_ = -1;
  double speed_ = 1.0;
  bool loop_ = true;
};

}  // namespace chaoreo
