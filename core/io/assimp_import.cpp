#include "core/io/assimp_import.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <set>

#include "core/io/bvh_document.h"
#include "core/io/fbx_precheck.h"
#include "core/io/file_error.h"
#include "core/io/finite_check.h"
#include "core/io/gltf_precheck.h"
#include "core/io/text_file.h"

namespace chaoreo {

namespace {

constexpr int kMaxImportFrames = 10'000'000;

struct Transform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

Eigen::Vector3d toEigen(const aiVector3D& v) {
  return {v.x, v.y, v.z};
}
Eigen::Quaterniond toEigen(const aiQuaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
}

Transform decompose(const aiMatrix4x4& m) {
  aiVector3D scale, position;
  aiQuaternion rotation;
  m.Decompose(scale, rotation, position);
  return {toEigen(position), toEigen(rotation), toEigen(scale)};
}

// The global transform of the nodes above `node` (not `node` itself).
aiMatrix4x4 ancestorsTransform(const aiNode* node) {
  aiMatrix4x4 m;
  for (const aiNode* p = node->mParent; p; p = p->mParent) m = p->mTransformation * m;
  return m;
}

std::vector<const aiNode*> pathFromRoot(const aiNode* node) {
  std::vector<const aiNode*> path;
  for (const aiNode* p = node; p; p = p->mParent) path.push_back(p);
  std::reverse(path.begin(), path.end());
  return path;
}

const aiNode* lowestCommonAncestor(const std::vector<const aiNode*>& nodes) {
  std::vector<const aiNode*> common = pathFromRoot(nodes.front());
  for (const aiNode* node : nodes) {
    const std::vector<const aiNode*> path = pathFromRoot(node);
    std::size_t n = 0;
    while (n < common.size() && n < path.size() && common[n] == path[n]) ++n;
    common.resize(n);
  }
  return common.back();  // non-empty: every path starts at the scene's root node
}

// Samples a key track at increasing times with a moving cursor (O(keys + frames)).
template <class Key, class Value, class Blend>
class TrackSampler {
 public:
  TrackSampler(const Key* keys, unsigned count, Blend blend)
      : keys_(keys), count_(count), blend_(blend) {}
  Value at(double time) {
    while (cursor_ + 1 < count_ && keys_[cursor_ + 1].mTime <= time) ++cursor_;
    const Key& a = keys_[cursor_];
    if (cursor_ + 1 >= count_ || time <= a.mTime) return toEigen(a.mValue);
    const Key& b = keys_[cursor_ + 1];
    const double span = b.mTime - a.mTime;
    const double w = span > 0.0 ? (time - a.mTime) / span : 0.0;
    return blend_(toEigen(a.mValue), toEigen(b.mValue), w);
  }

 private:
  const Key* keys_;
  unsigned count_;
  Blend blend_;
  unsigned cursor_ = 0;
};

struct Timing {
  double start = 0.0;  // ticks
  double step = 1.0;   // ticks per frame
  int frames = 1;
  double ticksPerSecond = 25.0;
};

Timing timingOf(const aiAnimation& animation, const std::optional<double>& framesPerSecond,
                const std::string& path) {
  Timing timing;
  timing.ticksPerSecond = animation.mTicksPerSecond > 0.0 ? animation.mTicksPerSecond : 25.0;
  double start = std::numeric_limits<double>::infinity();
  double end = -std::numeric_limits<double>::infinity();
  unsigned densest = 0;
  double densestSpan = 0.0;
  auto consider = [&](double first, double last, unsigned count) {
    start = std::min(start, first);
    end = std::max(end, last);
    if (count > densest) {
      densest = count;
      densestSpan = last - first;
    }
  };
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim& ch = *animation.mChannels[c];
    if (ch.mNumRotationKeys)
      consider(ch.mRotationKeys[0].mTime, ch.mRotationKeys[ch.mNumRotationKeys - 1].mTime,
               ch.mNumRotationKeys);
    if (ch.mNumPositionKeys)
      consider(ch.mPositionKeys[0].mTime, ch.mPositionKeys[ch.mNumPositionKeys - 1].mTime,
               ch.mNumPositionKeys);
  }
  if (!std::isfinite(start)) return timing;  // no keys at all: one rest frame
  timing.start = start;
  if (framesPerSecond) {
    timing.step = timing.ticksPerSecond / *framesPerSecond;
  } else if (densest >= 2 && densestSpan > 0.0) {
    // Sparse keyframes (under 24 per second) are sampled at 30 fps so the motion between
    // them is kept; sampled motion keeps its own rate.
    const double keyStep = densestSpan / (densest - 1);
    timing.step = keyStep > timing.ticksPerSecond / 24.0 ? timing.ticksPerSecond / 30.0 : keyStep;
  } else {
    timing.step = timing.ticksPerSecond / 30.0;
  }
  if (!frameTimeInRange(timing.step / timing.ticksPerSecond)) {
    throw FileError(path, 0,
                    fmt::format("the key times give a frame time of {} s, outside ({} s, {} s)",
                                timing.step / timing.ticksPerSecond, kMinFrameTimeSeconds,
                                kMaxFrameTimeSeconds));
  }
  const double frames = std::floor((end - start) / timing.step + 1e-6) + 1.0;
  if (!(frames <= kMaxImportFrames)) {
    throw FileError(
        path, 0,
        fmt::format("animation would need {} frames (limit {})", frames, kMaxImportFrames));
  }
  timing.frames = static_cast<int>(frames);
  return timing;
}

struct SkeletonNodes {
  std::vector<const aiNode*> joints;  // parents first
  std::vector<int> parents;
  std::vector<std::pair<int, const aiNode*>> endSites;
};

SkeletonNodes collectSkeleton(const aiNode* root, const std::set<const aiNode*>& animated) {
  // Nodes that are animated or lead to an animated node.
  std::set<const aiNode*> needed;
  for (const aiNode* node : animated) {
    for (const aiNode* p = node; p && !needed.count(p); p = p->mParent) {
      needed.insert(p);
      if (p == root) break;
    }
  }
  SkeletonNodes result;
  std::vector<std::pair<const aiNode*, int>> stack{{root, -1}};
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(result.joints.size());
    result.joints.push_back(node);
    result.parents.push_back(parent);
    // Push children in reverse so that they come out in file order.
    for (unsigned c = node->mNumChildren; c-- > 0;) {
      const aiNode* child = node->mChildren[c];
      if (needed.count(child)) {
        stack.emplace_back(child, index);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      const aiNode* child = node->mChildren[c];
      if (!needed.count(child) && child->mNumChildren == 0 && child->mNumMeshes == 0) {
        result.endSites.emplace_back(index, child);
      }
    }
  }
  return result;
}

}  // namespace

Clip loadWithAssimp(const std::filesystem::path& path, const AssimpImportOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw FileError(name, 0, "no such file");
  // Assimp reads the whole file (and builds its scene) before we see a count: refuse what is
  // over the input limit first (docs/limits.md).
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(name, 0, "cannot read size: " + ec.message());
  if (bytes > kMaxInputFileBytes) {
    throw FileError(
        name, 0, fmt::format("file is {} bytes, over the limit of {}", bytes, kMaxInputFileBytes));
  }
  // What Assimp would crash on is refused first (gltf_precheck.h, fbx_precheck.h); the copy
  // is freed before Assimp reads the file again.
  {
    const std::string contents = readWholeFile(path);
    precheckGltfForAssimp(path, contents);
    precheckFbxForAssimp(path, contents);
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(name, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode) {
    throw FileError(name, 0, fmt::format("cannot be read: {}", importer.GetErrorString()));
  }
  std::vector<const aiAnimation*> skeletal;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    if (scene->mAnimations[a]->mNumChannels > 0) skeletal.push_back(scene->mAnimations[a]);
  }
  if (skeletal.empty()) {
    throw FileError(name, 0, "holds no skeletal animation (no animation drives any node)");
  }
  if (options.animation < 0 || options.animation >= static_cast<int>(skeletal.size())) {
    throw FileError(name, 0,
                    fmt::format("has {} skeletal animations; animation {} does not exist",
                                skeletal.size(), options.animation));
  }
  const aiAnimation& animation = *skeletal[options.animation];

  Clip clip;
  clip.sourcePath = name;
  clip.name = animation.mName.length ? animation.mName.C_Str() : path.stem().string();
  if (skeletal.size() > 1) {
    clip.warnings.push_back(fmt::format("file holds {} animations; imported number {} ('{}')",
                                        skeletal.size(), options.animation, clip.name));
  }
  std::map<const aiNode*, const aiNodeAnim*> channelOf;
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim* channel = animation.mChannels[c];
    const aiNode* node = scene->mRootNode->FindNode(channel->mNodeName);
    if (!node) {
      clip.warnings.push_back(fmt::format("animation channel for unknown node '{}' ignored",
                                          channel->mNodeName.C_Str()));
      continue;
    }
    channelOf[node] = channel;
  }
  if (channelOf.empty()) {
    throw FileError(name, 0,
                    "holds no skeletal animation (its channels name no node of the scene)");
  }
  std::vector<const aiNode*> animatedList;
  std::set<const aiNode*> animated;
  for (const auto& [node, channel] : channelOf) {
    animatedList.push_back(node);
    animated.insert(node);
  }
  const aiNode* rootNode = lowestCommonAncestor(animatedList);
  const SkeletonNodes nodes = collectSkeleton(rootNode, animated);

  // What sits above the root joint is baked into it; its scale into every length.
  const Transform above = decompose(ancestorsTransform(rootNode));
  const double scale = above.scale.mean();
  if ((above.scale.array() - scale).abs().maxCoeff() > 1e-4 * std::abs(scale)) {
    clip.warnings.push_back("non-uniform scale above the skeleton replaced by its mean");
  }

  // Same limits as a BVH clip (bvh_document.h), checked before the motion is allocated.
  if (nodes.joints.size() > static_cast<std::size_t>(kMaxBvhJoints)) {
    throw FileError(name, 0,
                    fmt::format("skeleton has {} joints, over the limit of {}", nodes.joints.size(),
                                kMaxBvhJoints));
  }
  const Timing timing = timingOf(animation, options.framesPerSecond, name);
  const int joints = static_cast<int>(nodes.joints.size());
  if (static_cast<long long>(timing.frames) * joints > kMaxBvhJointFrames) {
    throw FileError(name, 0,
                    fmt::format("animation of {} frames x {} joints is over the limit of {}",
                                timing.frames, joints, kMaxBvhJointFrames));
  }
  std::vector<Transform> rest(joints);
  std::vector<bool> translated(joints, false);
  bool scaledJoint = false;
  for (int j = 0; j < joints; ++j) {
    rest[j] = decompose(nodes.joints[j]->mTransformation);
    if ((rest[j].scale.array() - 1.0).abs().maxCoeff() > 1e-4) scaledJoint = true;
    const auto it = channelOf.find(nodes.joints[j]);
    if (it == channelOf.end()) continue;
    const aiNodeAnim& ch = *it->second;
    for (unsigned k = 0; k < ch.mNumPositionKeys && !translated[j]; ++k) {
      translated[j] = (toEigen(ch.mPositionKeys[k].mValue) - rest[j].translation).norm() > 1e-9;
    }
    if (ch.mNumScalingKeys > 0) {
      for (unsigned k = 0; k < ch.mNumScalingKeys; ++k) {
        if ((toEigen(ch.mScalingKeys[k].mValue).array() - 1.0).abs().maxCoeff() > 1e-4)
          scaledJoint = true;
      }
    }
  }
  if (scaledJoint) clip.warnings.push_back("joint scale is not supported and was ignored");

  auto placeRoot = [&](const Eigen::Vector3d& t) {
    return Eigen::Vector3d(above.translation + above.rotation * (scale * t));
  };
  Skeleton& skeleton = clip.skeleton;
  skeleton.positionConvention = PositionConvention::Replace;
  for (int j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = nodes.joints[j]->mName.C_Str();
    joint.parent = nodes.parents[j];
    joint.offset =
        j == 0 ? placeRoot(rest[j].translation) : Eigen::Vector3d(scale * rest[j].translation);
    if (translated[j])
      joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    joint.channels.insert(joint.channels.end(),
                          {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    skeleton.joints.push_back(std::move(joint));
  }
  for (const auto& [joint, node] : nodes.endSites) {
    skeleton.endSites.push_back({joint, scale * decompose(node->mTransformation).translation});
  }

  clip.motion = Motion(skeleton, timing.frames, timing.step / timing.ticksPerSecond);
  auto slerp = [](const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double w) {
    return a.slerp(w, b);
  };
  auto lerp = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double w) -> Eigen::Vector3d {
    return (1.0 - w) * a + w * b;
  };
  for (int j = 0; j < joints; ++j) {
    const auto it = channelOf.find(nodes.joints[j]);
    const aiNodeAnim* ch = it == channelOf.end() ? nullptr : it->second;
    auto rotations = clip.motion.rotations(j);
    if (ch && ch->mNumRotationKeys > 0) {
      TrackSampler<aiQuatKey, Eigen::Quaterniond, decltype(slerp)> sampler(
          ch->mRotationKeys, ch->mNumRotationKeys, slerp);
      for (int f = 0; f < timing.frames; ++f)
        rotations[f] = sampler.at(timing.start + f * timing.step).normalized();
    } else {
      std::fill(rotations.begin(), rotations.end(), rest[j].rotation);
    }
    if (j == 0) {
      for (auto& q : rotations) q = (above.rotation * q).normalized();
    }
    if (!translated[j]) continue;
    auto translations = clip.motion.translations(j);
    TrackSampler<aiVectorKey, Eigen::Vector3d, decltype(lerp)> sampler(ch->mPositionKeys,
                                                                       ch->mNumPositionKeys, lerp);
    for (int f = 0; f < timing.frames; ++f) {
      const Eigen::Vector3d t = sampler.at(timing.start + f * timing.step);
      translations[f] = j == 0 ? placeRoot(t) : Eigen::Vector3d(scale * t);
    }
  }
  clip.motion.makeSignContinuous();
  // A number no writer could write back (a translation of 1e39 is read as inf): refused here,
  // naming the file, not later by an exporter that cannot say where it came from (issue 15).
  if (const std::string what = firstValueOutOfRange(clip); !what.empty()) {
    throw FileError(name, 0,
                    fmt::format("{} is not a finite number within ±{:g}", what, kMaxLengthValue));
  }
  return clip;
}

}  // namespace chaoreo
