#include "ui/audio/stretched_sound_stream.h"

#include <cstring>
#include <span>

namespace chaoreo {

StretchedSoundStream::StretchedSoundStream(std::shared_ptr<const DecodedAudio> audio,
                                           double startSeconds, double speed, QObject* parent)
    : QIODevice(parent),
      audio_(std::move(audio)),
      // The samples are shared with the decoded track, not copied.
      stretch_(std::shared_ptr<const std::vector<float>>(audio_, &audio_->samples),
               audio_->sampleRate, startSeconds, speed) {
  open(QIODevice::ReadOnly);
}

QAudioFormat StretchedSoundStream::format() const {
  QAudioFormat format;
  format.setSampleRate(audio_->sampleRate);
  format.setChannelCount(1);
  format.setSampleFormat(QAudioFormat::Float);
  return format;
}

double StretchedSoundStream::soundSecondsAtProcessed(qint64 processedMicroseconds) const {
  const auto samples = static_cast<std::int64_t>(
      static_cast<double>(processedMicroseconds) * 1e-6 * audio_->sampleRate + 0.5);
  return stretch_.soundSecondsAt(samples);
}

qint64 StretchedSoundStream::bytesAvailable() const {
  // Stretched on demand: as much as the sink wants, until the sound ends.
  return ended_ ? QIODevice::bytesAvailable() : QIODevice::bytesAvailable() + (1 << 16);
}

qint64 StretchedSoundStream::readData(char* data, qint64 maxSize) {
  const auto count = static_cast<std::size_t>(maxSize) / sizeof(float);
  if (count == 0) return 0;
  std::vector<float> block(count);
  const std::size_t n = stretch_.read(block);
  if (n < count) ended_ = true;
  std::memcpy(data, block.data(), n * sizeof(float));
  return static_cast<qint64>(n * sizeof(float));
}

}  // namespace chaoreo
