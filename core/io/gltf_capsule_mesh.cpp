#include "core/io/gltf_capsule_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/motion/forward_kinematics.h"

namespace chaoreo {

namespace {

constexpr int kSegments = 10;  // vertices around each ring
constexpr int kCapRings = 3;   // rings per hemisphere, equator included

// Any unit vector perpendicular to `axis`.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return axis.cross(helper).normalized();
}

void appendCapsule(CapsuleMesh& mesh, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                   double radius, std::uint16_t joint) {
  const Eigen::Vector3d axis = (end - start).normalized();
  const Eigen::Vector3d u = perpendicular(axis);
  const Eigen::Vector3d v = axis.cross(u);  // u x v == axis
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    mesh.positions.push_back(p.cast<float>());
    mesh.normals.push_back(n.normalized().cast<float>());
    mesh.joints.push_back(joint);
  };
  add(start - radius * axis, -axis);  // bottom pole
  // Rings from the bottom cap's first latitude up to the top cap's last.
  for (int ring = 0; ring < 2 * kCapRings; ++ring) {
    const bool bottom = ring < kCapRings;
    const int k = bottom ? ring + 1 : 2 * kCapRings - ring;  // 1..H then H..1
    const double phi = (M_PI / 2.0) * k / kCapRings;         // 0 at the pole, pi/2 at the equator
    const Eigen::Vector3d center = bottom ? start : end;
    const double along = (bottom ? -1.0 : 1.0) * std::cos(phi);
    for (int s = 0; s < kSegments; ++s) {
      const double theta = 2.0 * M_PI * s / kSegments;
      const Eigen::Vector3d dir = std::cos(theta) * u + std::sin(theta) * v;
      const Eigen::Vector3d normal = std::sin(phi) * dir + along * axis;
      add(center + radius * normal, normal);
    }
  }
  add(end + radius * axis, axis);  // top pole
  const std::uint32_t bottomPole = first;
  const std::uint32_t topPole = first + 1 + 2 * kCapRings * kSegments;
  auto ringVertex = [&](int ring, int s) {
    return first + 1 + static_cast<std::uint32_t>(ring * kSegments + (s % kSegments));
  };
  for (int s = 0; s < kSegments; ++s) {
    mesh.indices.insert(mesh.indices.end(), {bottomPole, ringVertex(0, s + 1), ringVertex(0, s)});
    for (int ring = 0; ring + 1 < 2 * kCapRings; ++ring) {
      const std::uint32_t a = ringVertex(ring, s), b = ringVertex(ring, s + 1);
      const std::uint32_t c = ringVertex(ring + 1, s + 1), d = ringVertex(ring + 1, s);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
    const int last = 2 * kCapRings - 1;
    mesh.indices.insert(mesh.indices.end(),
                        {topPole, ringVertex(last, s), ringVertex(last, s + 1)});
  }
}

}  // namespace

CapsuleMesh buildCapsuleMesh(const Skeleton& skeleton) {
  if (skeleton.jointCount() > 65535) {
    throw std::invalid_argument("a capsule mesh supports at most 65535 joints");
  }
  const WorldPose rest = forwardKinematics(skeleton, restPosture(skeleton));
  const double height = skeleton.restHeight();
  const double minLength = 1e-4 * height;
  CapsuleMesh mesh;
  auto bone = [&](int joint, const Eigen::Vector3d& tip) {
    const Eigen::Vector3d& base = rest.jointPositions[joint];
    const double length = (tip - base).norm();
    if (!(length > minLength)) return;
    const double radius = std::min(0.03 * height, 0.3 * length);
    appendCapsule(mesh, base, tip, radius, static_cast<std::uint16_t>(joint));
  };
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent >= 0) bone(parent, rest.jointPositions[j]);
  }
  for (std::size_t e = 0; e < skeleton.endSites.size(); ++e) {
    bone(skeleton.endSites[e].joint, rest.endSitePositions[e]);
  }
  return mesh;
}

}  // namespace chaoreo
