#pragma once
// Builds the in-memory glTF 2.0 document of a clip (tinygltf::Model): one root node holding
// the joint hierarchy (end sites as leaf nodes named "<joint>_End"), one animation with a
// rotation channel per joint and a translation channel per joint that has a translation
// track, all sampled LINEAR at the clip's frame times; optionally a capsule mesh skinned to
// the joints. Lengths are written as they are in the clip (prepare it first: export_prepare.h).

#include "core/io/gltf_tinygltf.h"
#include "core/motion/motion.h"
#include "core/util/progress.h"

namespace chaoreo {

struct GltfModelOptions {
  bool mesh = false;  // add the skinned capsule figure (gltf_capsule_mesh.h)
};

// Node layout: 0 = root, 1 + j = joint j, 1 + jointCount + e = end site e, then the mesh node.
inline int gltfJointNode(int joint) {
  return 1 + joint;
}

// Throws std::invalid_argument for a clip without frames or joints; Cancelled on request.
tinygltf::Model gltfModelFromClip(const Clip& clip, const GltfModelOptions& options = {},
                                  const Progress& progress = {});

}  // namespace chaoreo
