#pragma once
// A bounded, seeded, uniform sample of the postures of a stream of clips (reservoir
// sampling, Vitter's algorithm R): the vocabularies of a corpus of any size are learned from
// at most `capacity` frames, each frame of the stream equally likely to be among them.
// While the stream has no more frames than the capacity the sample is the whole stream, in
// order, and remembers where each clip ends: training on it is then training on the corpus.
// Memory: capacity x joints x 32 bytes, whatever the stream's length.

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "core/grammar/clip_reading.h"
#include "core/motion/motion.h"

namespace chaoreo {

class PostureSample {
 public:
  // `joints`: the skeleton joints to keep (the modelled ones). Throws std::invalid_argument
  // for capacity < 1.
  PostureSample(std::vector<int> joints, long long capacity, std::uint64_t seed);

  // Offers every frame of `clip`, in order; the same clips in the same order with the same
  // seed give the same sample.
  void add(const Clip& clip);
  // The same, converting only the frames the sample takes when the reading is not a whole clip.
  void add(const ClipReading& reading);

  long long capacity() const { return capacity_; }
  long long framesSeen() const { return seen_; }
  long long size() const {
    return static_cast<long long>(samples_.empty() ? 0 : samples_[0].size());
  }
  // Whether every frame offered is held (in stream order).
  bool complete() const { return seen_ <= capacity_; }
  // The normalised rotations of joints[slot], one per sampled frame.
  std::span<const Eigen::Quaterniond> samples(std::size_t slot) const { return samples_.at(slot); }
  const std::vector<int>& joints() const { return joints_; }
  // Frames of each clip added, in order (the clip boundaries of a complete sample).
  const std::vector<int>& clipFrames() const { return clipFrames_; }

 private:
  std::vector<int> joints_;
  long long capacity_;
  std::mt19937_64 rng_;
  long long seen_ = 0;
  std::vector<std::vector<Eigen::Quaterniond>> samples_;  // per slot
  std::vector<int> clipFrames_;
  std::vector<std::pair<long long, int>> replacements_;  // scratch: (slot index, clip frame)
  std::vector<int> taken_;                               // scratch: frames to convert
  std::vector<int> rowOf_;                               // scratch: clip frame -> converted row
};

}  // namespace chaoreo
