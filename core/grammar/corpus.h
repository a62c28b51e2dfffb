#pragma once
// A training corpus: clips of one genre that share one skeleton, and the joints to leave out.

#include <optional>
#include <string>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace chaoreo {

// Which joints the grammar models. A masked-out joint (fingers, zero-length helper joints,
// end effectors the genre never uses) gets no vocabulary, no graph and no influence-diagram
// node; GrammarModel::snap returns kUnmodelledState for it.
struct JointMask {
  std::vector<bool> modelled;  // per skeleton joint

  static JointMask all(const Skeleton& skeleton);
  // Every joint except those named. Throws std::invalid_argument naming the first unknown name.
  static JointMask excluding(const Skeleton& skeleton, const std::vector<std::string>& names);

  bool isModelled(int joint) const { return modelled.at(joint); }
  int modelledCount() const;
};

// Every clip has exactly `skeleton`'s joints, parents and channel layout (offsets may differ:
// they do not enter the grammar, which models rotations only).
class Corpus {
 public:
  // Throws std::invalid_argument when `clips` is empty or when a clip's skeleton differs from
  // the first one; the message names both clips and the first difference
  // ("61_10.bvh differs from 60_01.bvh: joint 3: 'lShldr' vs 'lShoulder'").
  explicit Corpus(std::vector<Clip> clips);

  const Skeleton& skeleton() const { return clips_.front().skeleton; }
  const std::vector<Clip>& clips() const { return clips_; }
  // Frames summed over the clips: the number of samples each joint contributes.
  long long frameCount() const;

 private:
  std::vector<Clip> clips_;
};

}  // namespace chaoreo
