#pragma once
// Playback's clock while the project has music: the sound track plays through Qt Multimedia
// (QMediaPlayer, FFmpeg backend, streaming the file) and the dance follows the player's
// position, so sound and picture cannot drift apart however long it plays. Without an audio
// output device (a headless box, CI), without a sound track, with its file missing, or while
// the dance time falls outside the music (before it starts, after it ends), it runs on the
// wall clock instead; the first time that happens for want of a device it says so once
// (statusMessage).
//
// At a speed other than 1x the pitch is kept: the song is decoded (once, in the background,
// DecodedSoundTrack), stretched by Rubber Band as a QAudioSink pulls it
// (StretchedSoundStream), and the dance follows the sink's processed time. Until the decode
// is there, the player plays at the rate (the pitch moves with it) and says so once.

#include <QElapsedTimer>
#include <QObject>
#include <filesystem>

#include "ui/playback/playback_clock.h"

class QAudioOutput;
class QAudioSink;
class QMediaPlayer;

namespace chaoreo {

class DecodedSoundTrack;
class Document;
class StretchedSoundStream;

class SoundTrackClock : public QObject, public PlaybackClock {
  Q_OBJECT

 public:
  explicit SoundTrackClock(Document* document, QObject* parent = nullptr);
  ~SoundTrackClock() override;

  // An audio output device exists (asked on first need: an editor that never plays music
  // never talks to the sound system).
  bool hasAudioDevice() const;
  // The last start() plays the sound and follows it (not the wall clock).
  bool followsSound() const { return followsSound_; }
  // ... through the pitch-keeping stretch (a speed other than 1x), not the player.
  bool keepsPitch() const { return stretched_ != nullptr; }

  void start(double seconds, double speed) override;
  void stop() override;
  double seconds() const override;

 signals:
  void statusMessage(const QString& message);

 private:
  void loadSource();
  // Plays through the stretch when the song is decoded; false leaves it to the player.
  bool startStretched(double soundSeconds, double speed);
  void stopStretched();

  Document* document_;
  mutable bool deviceChecked_ = false;
  mutable bool hasDevice_ = false;
  bool saidNoDevice_ = false;
  bool followsSound_ = false;
  QMediaPlayer* player_ = nullptr;
  QAudioOutput* output_ = nullptr;
  std::filesystem::path source_;
  TimerClock wall_;
  // The player reports its position every few ms; between reports the wall clock fills in.
  mutable double lastPosition_ = -1.0;
  mutable QElapsedTimer sinceReport_;
  double speed_ = 1.0;
  double offset_ = 0.0;
  DecodedSoundTrack* decoded_;
  QAudioSink* sink_ = nullptr;
  StretchedSoundStream* stretched_ = nullptr;
  bool saidPitchMoves_ = false;
};

}  // namespace chaoreo
