#include "core/io/bvh_writer.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/io/finite_check.h"
#include "core/io/text_file.h"
#include "core/motion/euler.h"

namespace chaoreo {

namespace {

// Longest "%.6f" text of a double we write: sign, 309 integer digits, point, 6 decimals.
constexpr std::size_t kMaxFixedChars = 1 + 309 + 1 + 6;

char* appendFixed(char* cursor, char* end, double value) {
  const auto [next, error] = std::to_chars(cursor, end, value, std::chars_format::fixed, 6);
  if (error != std::errc{}) throw std::length_error("BVH value does not fit its buffer");
  return next;
}

void appendIndent(std::string& out, int depth) { out.append(static_cast<std::size_t>(depth), '\t'); }

void appendOffset(std::string& out, const Eigen::Vector3d& o) {
  fmt::format_to(std::back_inserter(out), "OFFSET {:.6f} {:.6f} {:.6f}\n", o.x(), o.y(), o.z());
}

std::vector<Channel> withRotationOrder(const std::vector<Channel>& channels, const std::string& order) {
  std::vector<Channel> result;
  for (Channel c : channels) {
    if (isPosition(c)) result.push_back(c);
  }
  for (char axis : order) result.push_back(static_cast<Channel>(static_cast<int>(Channel::Xrotation) + (axis - 'X')));
  return result;
}

}  // namespace

std::string formatBvh(const BvhDocument& doc, const Progress& progress) {
  const Skeleton& s = doc.skeleton;
  std::string out;
  out.reserve(64 * s.joints.size() + doc.values.size() * 11);
  out += "HIERARCHY\n";
  std::vector<int> depth(s.joints.size(), 0);
  // Joints are parents-first; close blocks when the next joint is not a descendant.
  auto closeTo = [&](int fromDepth, int toDepth) {
    for (int d = fromDepth; d >= toDepth; --d) {
      appendIndent(out, d);
      out += "}\n";
    }
  };
  int openDepth = -1;
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const Joint& joint = s.joints[j];
    depth[j] = joint.parent < 0 ? 0 : depth[joint.parent] + 1;
    if (openDepth >= depth[j]) closeTo(openDepth, depth[j]);
    appendIndent(out, depth[j]);
    out += joint.parent < 0 ? "ROOT " : "JOINT ";
    out += joint.name;
    out += "\n";
    appendIndent(out, depth[j]);
    out += "{\n";
    appendIndent(out, depth[j] + 1);
    appendOffset(out, joint.offset);
    if (!joint.channels.empty()) {
      appendIndent(out, depth[j] + 1);
      fmt::format_to(std::back_inserter(out), "CHANNELS {}", joint.channels.size());
      for (Channel c : joint.channels) fmt::format_to(std::back_inserter(out), " {}", channelName(c));
      out += "\n";
    }
    for (const EndSite& site : s.endSites) {
      if (site.joint != static_cast<int>(j)) continue;
      appendIndent(out, depth[j] + 1);
      out += "End Site\n";
      appendIndent(out, depth[j] + 1);
      out += "{\n";
      appendIndent(out, depth[j] + 2);
      appendOffset(out, site.offset);
      appendIndent(out, depth[j] + 1);
      out += "}\n";
    }
    openDepth = depth[j];
  }
  if (openDepth >= 0) closeTo(openDepth, 0);
  fmt::format_to(std::back_inserter(out), "MOTION\nFrames: {}\nFrame Time: {:.7f}\n", doc.frameCount,
                 doc.frameTime);
  const std::size_t stride = static_cast<std::size_t>(s.channelCount());
  // The motion block is nearly all of the file: format each row into a stack buffer with
  // std::to_chars (shortest exact fixed notation, no locale) instead of fmt through a back
  // inserter, which made a 10,000-frame export three times slower.
  std::vector<char> line;
  for (int f = 0; f < doc.frameCount; ++f) {
    if (f % 256 == 0) progress.check();  // a 10,000-frame clip takes ~100 ms or more
    const double* row = doc.values.data() + static_cast<std::size_t>(f) * stride;
    line.resize(stride * kMaxFixedChars + 1);
    char* cursor = line.data();
    char* const end = line.data() + line.size();
    for (std::size_t c = 0; c < stride; ++c) {
      if (c) *cursor++ = ' ';
      if (!std::isfinite(row[c])) {
        // A reader would reject "nan"/"inf" far from its cause; fail here, naming the value.
        throw std::invalid_argument(fmt::format("BVH export: frame {} channel {} is not a finite number",
                                                f, c));
      }
      cursor = appendFixed(cursor, end, row[c]);
    }
    *cursor++ = '\n';
    out.append(line.data(), cursor);
  }
  return out;
}

BvhDocument bvhFromClip(const Clip& clip, const BvhExportOptions& options,
                        const Progress& progress) {
  BvhDocument doc;
  doc.skeleton = clip.skeleton;
  if (options.rotationOrder) {
    const std::string& order = *options.rotationOrder;
    if (order.size() != 3 || order.find('X') == std::string::npos || order.find('Y') == std::string::npos ||
        order.find('Z') == std::string::npos) {
      throw std::invalid_argument("rotation order must be a permutation of XYZ, got '" + order + "'");
    }
    for (Joint& j : doc.skeleton.joints) j.channels = withRotationOrder(j.channels, order);
  }
  // Readers disagree on position channels (docs/bvh.md): write the whole local translation
  // in the channels and 0 in OFFSET on those axes, so that additive and replace readers
  // (three.js, Blender) place the joint in the same spot.
  for (int j = 0; j < doc.skeleton.jointCount(); ++j) {
    for (Channel c : doc.skeleton.joints[j].channels) {
      if (isPosition(c)) doc.skeleton.joints[j].offset[axisOf(c)] = 0.0;
    }
  }
  doc.skeleton.positionConvention = PositionConvention::Additive;
  const Skeleton& s = doc.skeleton;
  const Motion& motion = clip.motion;
  doc.frameCount = motion.frameCount();
  doc.frameTime = motion.frameTime();
  const std::size_t stride = static_cast<std::size_t>(s.channelCount());
  doc.values.assign(stride * static_cast<std::size_t>(doc.frameCount), 0.0);

  int column = 0;
  for (int j = 0; j < s.jointCount(); ++j) {
    progress.check();
    const Joint& joint = s.joints[j];
    std::array<int, 3> axes{};
    std::array<int, 3> rotationColumns{};
    int rotationCount = 0;
    for (std::size_t k = 0; k < joint.channels.size(); ++k) {
      const Channel c = joint.channels[k];
      const int col = column + static_cast<int>(k);
      if (isPosition(c)) {
        for (int f = 0; f < doc.frameCount; ++f) {
          const Eigen::Vector3d t = motion.localTranslation(clip.skeleton, j, f);
          const double v = t[axisOf(c)];  // OFFSET is 0 on this axis (above)
          doc.values[static_cast<std::size_t>(f) * stride + col] = v;
        }
      } else if (rotationCount < 3) {
        axes[rotationCount] = axisOf(c);
        rotationColumns[rotationCount] = col;
        ++rotationCount;
      }
    }
    if (rotationCount == 3) {
      std::array<double, 3> previous{0, 0, 0};
      for (int f = 0; f < doc.frameCount; ++f) {
        previous = quaternionToEuler(motion.rotation(j, f), axes, previous);
        for (int k = 0; k < 3; ++k) doc.values[static_cast<std::size_t>(f) * stride + rotationColumns[k]] = previous[k];
      }
    } else if (rotationCount > 0) {
      // Fewer than three rotation channels cannot hold an arbitrary rotation: keep the
      // angle about each listed axis (exact for rotations about that axis alone).
      for (int f = 0; f < doc.frameCount; ++f) {
        const Eigen::Quaterniond& q = motion.rotation(j, f);
        for (int k = 0; k < rotationCount; ++k) {
          const double angle = 2.0 * std::atan2(q.coeffs()[axes[k]], q.w()) * 180.0 / M_PI;
          doc.values[static_cast<std::size_t>(f) * stride + rotationColumns[k]] = angle;
        }
      }
    }
    column += static_cast<int>(joint.channels.size());
  }
  return doc;
}

void saveBvh(const std::filesystem::path& path, const Clip& clip, const BvhExportOptions& options) {
  requireFiniteClip(clip);
  writeFileAtomically(path, formatBvh(bvhFromClip(clip, options)));
}

}  // namespace chaoreo
