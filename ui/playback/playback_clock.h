#pragma once
// Where playback reads the time from. PlaybackController asks its clock which dance time it
// is at every tick and shows that frame, so whatever drives the clock drives the picture:
// the sound card's position when a sound track plays (SoundTrackClock), the wall clock
// otherwise (TimerClock). Dance time is seconds from frame 0 of the shown clip.

#include <QElapsedTimer>

namespace chaoreo {

class PlaybackClock {
 public:
  virtual ~PlaybackClock() = default;
  // Runs from dance time `seconds`, `speed` times as fast as real time.
  virtual void start(double seconds, double speed) = 0;
  virtual void stop() = 0;
  // The dance time now (while stopped: where it stopped).
  virtual double seconds() const = 0;
};

// The wall clock: exact, and what plays when there is no sound or no audio device.
class TimerClock final : public PlaybackClock {
 public:
  void start(double seconds, double speed) override {
    origin_ = seconds;
    speed_ = speed;
    running_ = true;
    elapsed_.start();
  }
  void stop() override {
    origin_ = seconds();
    running_ = false;
  }
  double seconds() const override {
    return running_ ? origin_ + static_cast<double>(elapsed_.nsecsElapsed()) * 1e-9 * speed_
                    : origin_;
  }

 private:
  QElapsedTimer elapsed_;
  double origin_ = 0.0;
  double speed_ = 1.0;
  bool running_ = false;
};

}  // namespace chaoreo
