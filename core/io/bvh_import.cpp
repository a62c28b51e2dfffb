#include "core/io/bvh_import.h"

#include <fmt/format.h>

#include <cmath>

#include "core/io/bvh_reader.h"

namespace chaoreo {

namespace {

// One Euler channel of a joint: where its angle sits in a frame row and its axis.
struct RotationChannel {
  int column = 0;
  int axis = 0;  // 0 = X, 1 = Y, 2 = Z
};

// Where each joint's values sit in a frame row.
struct JointColumns {
  RotationChannel rotations[3];
  int rotationCount = 0;
  int positionColumn[3] = {-1, -1, -1};  // per axis X, Y, Z
};

std::vector<JointColumns> columnsOf(const Skeleton& skeleton) {
  std::vector<JointColumns> result(skeleton.joints.size());
  int column = 0;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    JointColumns& c = result[j];
    for (Channel ch : skeleton.joints[j].channels) {
      if (isRotation(ch)) {
        c.rotations[c.rotationCount++] = {column, axisOf(ch)};
      } else {
        c.positionColumn[axisOf(ch)] = column;
      }
      ++column;
    }
  }
  return result;
}

Eigen::Vector3d positionChannels(const JointColumns& c, const double* row,
                                 const Eigen::Vector3d& fallback) {
  Eigen::Vector3d p = fallback;
  for (int axis = 0; axis < 3; ++axis) {
    if (c.positionColumn[axis] >= 0) p[axis] = row[c.positionColumn[axis]];
  }
  return p;
}

// (w, v) * (co, s e_a) = (w co - s v_a, co v + s w e_a + s (v x e_a)), written out for the
// axis A = a with b = a + 1 and d = a + 2 (mod 3), so that v stays in registers and no index
// is computed per factor; the terms it leaves out are exact zeros, so the result equals the
// full Hamilton product.
template <int A>
void multiplyByAxisRotation(double& w, double (&v)[3], double s, double co) {
  constexpr int B = (A + 1) % 3, D = (A + 2) % 3;
  const double wa = w * co - s * v[A];
  const double va = v[A] * co + s * w;
  const double vb = v[B] * co + s * v[D];
  const double vd = v[D] * co - s * v[B];
  w = wa;
  v[A] = va;
  v[B] = vb;
  v[D] = vd;
}

constexpr double kHalfDegToRad = M_PI / 360.0;

// One Euler channel's factor applied to (w, v). A zero angle (common: fingers, toes, unused
// channels) is the identity factor, skipped. Always inlined, so that (w, v) stay in registers
// across a joint's channels (GCC keeps the calls otherwise, with v in memory).
template <int A>
[[gnu::always_inline]] inline void applyChannel(double& w, double (&v)[3], double angle) {
  if (angle == 0.0) return;
  const double half = angle * kHalfDegToRad;
  multiplyByAxisRotation<A>(w, v, std::sin(half), std::cos(half));
}

// The joint's rotation at one frame: the product of its Euler channels in file order.
Eigen::Quaterniond rotationFromChannels(const JointColumns& c, const double* row) {
  double w = 1.0, v[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < c.rotationCount; ++k) {
    const RotationChannel channel = c.rotations[k];
    const double angle = row[channel.column];
    switch (channel.axis) {
      case 0:
        applyChannel<0>(w, v, angle);
        break;
      case 1:
        applyChannel<1>(w, v, angle);
        break;
      default:
        applyChannel<2>(w, v, angle);
        break;
    }
  }
  return Eigen::Quaterniond(w, v[0], v[1], v[2]);
}

// rotationFromChannels for a joint with three rotation channels about axes A0, A1, A2 (a
// permutation: a joint cannot list a channel twice), with the loop and the axis switch
// resolved at compile time. Same factors in the same order, so the same bits.
template <int A0, int A1, int A2>
Eigen::Quaterniond rotationFromThreeChannels(const JointColumns& c, const double* row) {
  double w = 1.0, v[3] = {0.0, 0.0, 0.0};
  applyChannel<A0>(w, v, row[c.rotations[0].column]);
  applyChannel<A1>(w, v, row[c.rotations[1].column]);
  applyChannel<A2>(w, v, row[c.rotations[2].column]);
  return Eigen::Quaterniond(w, v[0], v[1], v[2]);
}

using RotationFunction = Eigen::Quaterniond (*)(const JointColumns&, const double*);

// The fastest rotationFromChannels for the joint's channels.
RotationFunction rotationFunctionFor(const JointColumns& c) {
  if (c.rotationCount != 3) return rotationFromChannels;
  const int order = c.rotations[0].axis * 9 + c.rotations[1].axis * 3 + c.rotations[2].axis;
  switch (order) {
    case 0 * 9 + 1 * 3 + 2:
      return rotationFromThreeChannels<0, 1, 2>;
    case 0 * 9 + 2 * 3 + 1:
      return rotationFromThreeChannels<0, 2, 1>;
    case 1 * 9 + 0 * 3 + 2:
      return rotationFromThreeChannels<1, 0, 2>;
    case 1 * 9 + 2 * 3 + 0:
      return rotationFromThreeChannels<1, 2, 0>;
    case 2 * 9 + 0 * 3 + 1:
      return rotationFromThreeChannels<2, 0, 1>;
    case 2 * 9 + 1 * 3 + 0:
      return rotationFromThreeChannels<2, 1, 0>;
    default:
      return rotationFromChannels;
  }
}

}  // namespace

PositionConventionGuess detectPositionConvention(const BvhDocument& doc) {
  const Skeleton& skeleton = doc.skeleton;
  const auto columns = columnsOf(skeleton);
  const int stride = skeleton.channelCount();
  int replaceVotes = 0, additiveVotes = 0;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (!skeleton.hasPositionChannels(j)) continue;
    const Eigen::Vector3d offset = skeleton.joints[j].offset;
    if (offset.norm() <= 1e-9) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int f = 0; f < doc.frameCount; ++f) {
      // Axes without a channel count as "at the offset" under replace and 0 under additive:
      // they cannot tell the two apart, so they are left out of the comparison.
      mean += positionChannels(columns[j], doc.values.data() + static_cast<std::size_t>(f) * stride,
                               Eigen::Vector3d::Zero());
    }
    if (doc.frameCount > 0) mean /= doc.frameCount;
    Eigen::Vector3d masked = offset;
    for (int axis = 0; axis < 3; ++axis) {
      if (columns[j].positionColumn[axis] < 0) masked[axis] = 0.0;
    }
    ((mean - masked).norm() < mean.norm() ? replaceVotes : additiveVotes)++;
  }
  PositionConventionGuess guess;
  if (replaceVotes + additiveVotes == 0) {
    guess.conventionsAgree = true;
    guess.reason =
        "every joint with position channels has a zero OFFSET, so both conventions agree";
  } else if (replaceVotes > additiveVotes) {
    guess.convention = PositionConvention::Replace;
    guess.reason = fmt::format(
        "position channels repeat the OFFSET ({} of {} translated joints): they replace it",
        replaceVotes, replaceVotes + additiveVotes);
  } else {
    guess.reason = fmt::format(
        "position channels are deltas around zero ({} of {} translated joints): added to OFFSET",
        additiveVotes, replaceVotes + additiveVotes);
  }
  return guess;
}

Clip clipFromBvh(const BvhDocument& doc, const BvhImportOptions& options) {
  Clip clip;
  clip.skeleton = doc.skeleton;
  clip.warnings = doc.warnings;
  clip.skeleton.positionConvention =
      options.positionConvention.value_or(detectPositionConvention(doc).convention);
  const bool additive = clip.skeleton.positionConvention == PositionConvention::Additive;

  const Skeleton& skeleton = clip.skeleton;
  clip.motion = Motion(skeleton, doc.frameCount, doc.frameTime);
  Motion& motion = clip.motion;
  const auto columns = columnsOf(skeleton);
  const std::size_t stride = static_cast<std::size_t>(skeleton.channelCount());
  const int joints = skeleton.jointCount();

  // Frame by frame, so each row of values is read once while it is in cache (joint by joint
  // walked the 3 MB of values once per joint); each joint's track is written sequentially.
  std::vector<Eigen::Quaterniond*> rotationTracks(joints);
  std::vector<RotationFunction> rotationFunctions(joints);
  std::vector<Eigen::Vector3d*> translationTracks(joints, nullptr);
  std::vector<Eigen::Vector3d> offsets(joints, Eigen::Vector3d::Zero());
  for (int j = 0; j < joints; ++j) {
    rotationTracks[j] = motion.rotations(j).data();
    rotationFunctions[j] = rotationFunctionFor(columns[j]);
    if (motion.hasTranslation(j)) {
      translationTracks[j] = motion.translations(j).data();
      // Replace: axes without a channel are 0, as in Blender's importer (bvh_loc - rest_head).
      if (additive) offsets[j] = skeleton.joints[j].offset;
    }
  }
  const double* row = doc.values.data();
  for (int f = 0; f < doc.frameCount; ++f, row += stride) {
    for (int j = 0; j < joints; ++j) {
      const JointColumns& c = columns[j];
      Eigen::Quaterniond* track = rotationTracks[j];
      const Eigen::Quaterniond q = rotationFunctions[j](c, row);
      track[f] = (f > 0 && track[f - 1].dot(q) < 0.0) ? Eigen::Quaterniond(-q.coeffs()) : q;
      if (translationTracks[j]) {
        translationTracks[j][f] = offsets[j] + positionChannels(c, row, Eigen::Vector3d::Zero());
      }
    }
  }
  return clip;
}

Clip loadBvh(const std::filesystem::path& path, const BvhImportOptions& options) {
  Clip clip = clipFromBvh(readBvhDocument(path), options);
  clip.name = path.stem().string();
  clip.sourcePath = path.string();
  return clip;
}

}  // namespace chaoreo
