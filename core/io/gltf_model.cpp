#include "core/io/gltf_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>

#include "core/io/gltf_capsule_mesh.h"
#include "core/motion/forward_kinematics.h"

namespace chaoreo {

namespace {

// Appends typed arrays to the model's one buffer, each in its own 4-byte aligned view.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  template <class T>
  int addAccessor(std::span<const T> scalars, int componentType, int type, int components,
                  int target = 0, bool withBounds = false) {
    auto& data = model_.buffers[0].data;
    data.resize((data.size() + 3) & ~std::size_t{3}, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = scalars.size_bytes();
    view.target = target;
    const std::size_t start = data.size();
    data.resize(start + scalars.size_bytes());
    std::memcpy(data.data() + start, scalars.data(), scalars.size_bytes());
    model_.bufferViews.push_back(std::move(view));

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = scalars.size() / static_cast<std::size_t>(components);
    if (withBounds) {
      accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
      accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < scalars.size(); ++i) {
        const auto c = i % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(scalars[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(scalars[i]));
      }
    }
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

std::vector<double> toVector(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

void addNodes(tinygltf::Model& model, const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  std::string rootName = clip.name.empty() ? "Chaoreo" : clip.name;
  if (s.findJoint(rootName)) rootName += "_root";  // Assimp and Blender match channels by name
  tinygltf::Node root;
  root.name = rootName;
  model.nodes.push_back(std::move(root));
  for (const Joint& joint : s.joints) {
    tinygltf::Node node;
    node.name = joint.name;
    if (!joint.offset.isZero()) node.translation = toVector(joint.offset);
    model.nodes.push_back(std::move(node));
  }
  for (int j = 0; j < s.jointCount(); ++j) {
    const int parent = s.joints[j].parent;
    model.nodes[parent < 0 ? 0 : gltfJointNode(parent)].children.push_back(gltfJointNode(j));
  }
  for (std::size_t e = 0; e < s.endSites.size(); ++e) {
    tinygltf::Node node;
    node.name = s.endSiteName(static_cast<int>(e));
    if (!s.endSites[e].offset.isZero()) node.translation = toVector(s.endSites[e].offset);
    const int index = static_cast<int>(model.nodes.size());
    model.nodes.push_back(std::move(node));
    model.nodes[gltfJointNode(s.endSites[e].joint)].children.push_back(index);
  }
}

void addAnimation(tinygltf::Model& model, BufferBuilder& buffers, const Clip& clip,
                  const Progress& progress) {
  const Motion& motion = clip.motion;
  const int frames = motion.frameCount();
  std::vector<float> times(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) times[f] = static_cast<float>(f * motion.frameTime());
  const int input = buffers.addAccessor<float>(times, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                               TINYGLTF_TYPE_SCALAR, 1, 0, true);
  tinygltf::Animation animation;
  animation.name = clip.name.empty() ? "Take" : clip.name;
  auto addChannel = [&](int output, int joint, const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(std::move(sampler));
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = gltfJointNode(joint);
    channel.target_path = path;
    animation.channels.push_back(std::move(channel));
  };
  std::vector<float> values;
  const int joints = clip.skeleton.jointCount();
  for (int j = 0; j < joints; ++j) {
    progress.check();
    progress.report(0.9 * j / joints, "animation");  // formatGltf reports 0.9 when serializing
    values.clear();
    for (const Eigen::Quaterniond& q : motion.rotations(j)) {
      const Eigen::Quaterniond n = q.normalized();
      values.insert(values.end(), {static_cast<float>(n.x()), static_cast<float>(n.y()),
                                   static_cast<float>(n.z()), static_cast<float>(n.w())});
    }
    addChannel(
        buffers.addAccessor<float>(values, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4), j,
        "rotation");
    if (!motion.hasTranslation(j)) continue;
    values.clear();
    for (const Eigen::Vector3d& t : motion.translations(j)) {
      values.insert(values.end(), {static_cast<float>(t.x()), static_cast<float>(t.y()),
                                   static_cast<float>(t.z())});
    }
    addChannel(
        buffers.addAccessor<float>(values, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3), j,
        "translation");
  }
  model.animations.push_back(std::move(animation));
}

// Returns the mesh node's index, or -1 when the skeleton yields no capsule at all.
int addCapsuleFigure(tinygltf::Model& model, BufferBuilder& buffers, const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  const CapsuleMesh capsules = buildCapsuleMesh(s);
  if (capsules.positions.empty()) return -1;
  std::vector<float> positions, normals, weights;
  std::vector<std::uint16_t> joints;
  for (std::size_t v = 0; v < capsules.positions.size(); ++v) {
    positions.insert(positions.end(), capsules.positions[v].data(),
                     capsules.positions[v].data() + 3);
    normals.insert(normals.end(), capsules.normals[v].data(), capsules.normals[v].data() + 3);
    joints.insert(joints.end(), {capsules.joints[v], 0, 0, 0});
    weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] =
      buffers.addAccessor<float>(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                 TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = buffers.addAccessor<float>(
      normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["JOINTS_0"] =
      buffers.addAccessor<std::uint16_t>(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                         TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["WEIGHTS_0"] = buffers.addAccessor<float>(
      weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices = buffers.addAccessor<std::uint32_t>(
      capsules.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 1,
      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

  tinygltf::Material material;
  material.name = "Capsule";
  material.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.85, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.7;
  model.materials.push_back(std::move(material));
  primitive.material = static_cast<int>(model.materials.size()) - 1;

  tinygltf::Mesh mesh;
  mesh.name = "Capsules";
  mesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(mesh));

  // The bind pose is the rest pose, where every joint's world transform is a translation.
  const WorldPose rest = forwardKinematics(s, restPosture(s));
  std::vector<float> inverseBind;
  tinygltf::Skin skin;
  skin.name = "Skeleton";
  skin.skeleton = 0;
  for (int j = 0; j < s.jointCount(); ++j) {
    skin.joints.push_back(gltfJointNode(j));
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 1>(0, 3) = (-rest.jointPositions[j]).cast<float>();
    inverseBind.insert(inverseBind.end(), m.data(), m.data() + 16);  // column-major, as glTF
  }
  skin.inverseBindMatrices = buffers.addAccessor<float>(inverseBind, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                        TINYGLTF_TYPE_MAT4, 16);
  model.skins.push_back(std::move(skin));

  tinygltf::Node node;
  node.name = "Figure";
  node.mesh = static_cast<int>(model.meshes.size()) - 1;
  node.skin = static_cast<int>(model.skins.size()) - 1;
  model.nodes.push_back(std::move(node));
  return static_cast<int>(model.nodes.size()) - 1;
}

}  // namespace

tinygltf::Model gltfModelFromClip(const Clip& clip, const GltfModelOptions& options,
                                  const Progress& progress) {
  if (clip.skeleton.jointCount() == 0) throw std::invalid_argument("the clip has no joints");
  if (clip.motion.frameCount() == 0) throw std::invalid_argument("the clip has no frames");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("Chaoreo ") + CHAOREO_VERSION;
  BufferBuilder buffers(model);
  addNodes(model, clip);
  addAnimation(model, buffers, clip, progress);
  tinygltf::Scene scene;
  scene.name = model.nodes[0].name;
  scene.nodes.push_back(0);
  if (options.mesh) {
    progress.check();
    // A skinned mesh node sits at the scene root: its own transform is ignored by the spec.
    const int figure = addCapsuleFigure(model, buffers, clip);
    if (figure >= 0) scene.nodes.push_back(figure);
  }
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) & ~std::size_t{3}, 0);
  return model;
}

}  // namespace chaoreo
