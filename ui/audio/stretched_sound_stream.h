#pragma once
// The sound track as a QAudioSink pulls it at a playback speed other than 1x, pitch kept
// (core/audio/pitch_keeping_stretch.h): mono 32-bit float samples, stretched as they are
// read. The sink's processed time is the clock: soundSecondsAtProcessed() says which sound
// time the speaker is playing, so the dance follows what is heard at 0.25x as at 2x.

#include <QAudioFormat>
#include <QIODevice>
#include <memory>

#include "core/audio/decoded_audio.h"
#include "core/audio/pitch_keeping_stretch.h"

namespace chaoreo {

class StretchedSoundStream : public QIODevice {
  Q_OBJECT

 public:
  // Plays `audio` from sound time `startSeconds` at `speed`. Opened for reading.
  StretchedSoundStream(std::shared_ptr<const DecodedAudio> audio, double startSeconds, double speed,
                       QObject* parent = nullptr);

  // The format the sink must be opened with.
  QAudioFormat format() const;
  // The sound time heard once the sink has played `processedMicroseconds` of this stream.
  double soundSecondsAtProcessed(qint64 processedMicroseconds) const;
  double speed() const { return stretch_.speed(); }

  bool isSequential() const override { return true; }
  qint64 bytesAvailable() const override;

 protected:
  qint64 readData(char* data, qint64 maxSize) override;
  qint64 writeData(const char*, qint64) override { return -1; }

 private:
  std::shared_ptr<const DecodedAudio> audio_;
  PitchKeepingStretch stretch_;
  bool ended_ = false;
};

}  // namespace chaoreo
