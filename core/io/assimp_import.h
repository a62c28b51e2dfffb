#pragma once
// Imports the skeletal animation of a glTF/GLB, FBX or Collada (DAE) file through Assimp
// into Chaoreo's motion model.
//
// What becomes the skeleton: the nodes that an animation channel drives, every node on the
// way from them up to their lowest common ancestor (that ancestor is the root joint), and
// childless, meshless nodes hanging from those joints (as end sites). Transforms of the
// nodes above the root joint are baked into the root, so world positions are preserved; their
// uniform scale is baked into every length. Frames are sampled uniformly from the keys
// (slerp for rotations, linear for translations).

#include <filesystem>
#include <optional>

#include "core/motion/motion.h"

namespace chaoreo {

struct AssimpImportOptions {
  // nullopt: the rate of the densest channel's keys (30 fps when that is under 24); else this rate.
  std::optional<double> framesPerSecond;
  // Which animation when a file holds several (by index, in file order); warnings say so.
  int animation = 0;
};

// Throws FileError(path, 0, problem) when the file is missing, Assimp cannot read it, or it
// holds no skeletal animation (no animation whose channels drive nodes of the scene).
Clip loadWithAssimp(const std::filesystem::path& path, const AssimpImportOptions& options = {});

}  // namespace chaoreo
