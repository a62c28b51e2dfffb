#include "core/audio/pitch_keeping_stretch.h"

#include <rubberband/RubberBandStretcher.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace chaoreo {
namespace {

using RubberBand::RubberBandStretcher;

// Real time (streamed, its speed fixed per stream); R2, the faster engine: one stretcher must
// keep up with playback on a laptop while the editor draws; one thread, the caller's (the
// audio sink's pull), so nothing else runs behind the editor's back.
constexpr RubberBandStretcher::Options kOptions = RubberBandStretcher::OptionProcessRealTime |
                                                  RubberBandStretcher::OptionEngineFaster |
                                                  RubberBandStretcher::OptionThreadingNever;

}  // namespace

PitchKeepingStretch::PitchKeepingStretch(std::shared_ptr<const std::vector<float>> samples,
                                         int sampleRate, double startSeconds, double speed)
    : samples_(std::move(samples)),
      sampleRate_(sampleRate),
      startSeconds_(std::max(startSeconds, 0.0)),
      speed_(std::clamp(speed, kMinPlaybackSpeed, kMaxPlaybackSpeed)) {
  if (!samples_ || sampleRate_ <= 0) throw std::invalid_argument("no sound to stretch");
  stretcher_ = std::make_unique<RubberBandStretcher>(static_cast<std::size_t>(sampleRate_), 1,
                                                     kOptions, 1.0 / speed_);
  stretcher_->setDebugLevel(0);
  next_ = std::min(static_cast<std::size_t>(std::llround(startSeconds_ * sampleRate_)),
                   samples_->size());
  // Silence first and the start delay dropped: output sample 0 plays input sample next_.
  std::vector<float> pad(stretcher_->getPreferredStartPad(), 0.0f);
  const float* channel = pad.data();
  if (!pad.empty()) stretcher_->process(&channel, pad.size(), false);
  toDrop_ = stretcher_->getStartDelay();
}

PitchKeepingStretch::~PitchKeepingStretch() = default;

void PitchKeepingStretch::feed() {
  const std::size_t left = samples_->size() - next_;
  const std::size_t wanted = std::max<std::size_t>(stretcher_->getSamplesRequired(), 256);
  const std::size_t n = std::min(wanted, left);
  const float* channel = samples_->data() + next_;
  next_ += n;
  finished_ = next_ >= samples_->size();
  stretcher_->process(&channel, n, finished_);
}

std::size_t PitchKeepingStretch::read(std::span<float> out) {
  std::size_t written = 0;
  while (written < out.size()) {
    int available = stretcher_->available();
    if (available < 0) break;  // everything fed has come out
    if (available == 0) {
      if (finished_) break;
      feed();
      continue;
    }
    if (toDrop_ > 0) {
      block_.resize(std::min<std::size_t>(toDrop_, static_cast<std::size_t>(available)));
      float* channel = block_.data();
      toDrop_ -= stretcher_->retrieve(&channel, block_.size());
      continue;
    }
    float* channel = out.data() + written;
    written += stretcher_->retrieve(
        &channel, std::min(out.size() - written, static_cast<std::size_t>(available)));
  }
  return written;
}

std::vector<float> stretchKeepingPitch(std::span<const float> samples, int sampleRate,
                                       double startSeconds, double speed) {
  PitchKeepingStretch stretch(
      std::make_shared<const std::vector<float>>(samples.begin(), samples.end()), sampleRate,
      startSeconds, speed);
  std::vector<float> out;
  std::vector<float> block(4096);
  while (const std::size_t n = stretch.read(block))
    out.insert(out.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

}  // namespace chaoreo
