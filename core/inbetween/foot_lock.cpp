#include "core/inbetween/foot_lock.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/inbetween/leg_ik.h"
#include "core/motion/forward_kinematics.h"

namespace chaoreo {

namespace {

double horizontal(const Eigen::Vector3d& v) {
  return std::hypot(v.x(), v.z());
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

FootLockResult lockPlantedFeet(const Skeleton& skeleton, Motion& motion, const Gap& gap,
                               const FootLockOptions& options) {
  FootLockResult result;
  const std::vector<LegChain> legs = findLegChains(skeleton);
  if (!options.enabled || legs.empty() || gap.length() <= 0) return result;
  const double height = skeleton.restHeight() > 0.0 ? skeleton.restHeight() : 1.0;
  const double fps = motion.frameTime() > 0.0 ? 1.0 / motion.frameTime() : 30.0;
  const int lo = std::max(0, gap.before - options.contextFrames);
  const int hi = std::min(motion.frameCount() - 1, gap.after + options.contextFrames);
  const auto known = [&](int f) { return f <= gap.before || f >= gap.after; };

  // Ankle positions of every frame read, fill included (frame f at index f - lo).
  std::vector<std::vector<Eigen::Vector3d>> ankle(legs.size());
  for (int f = lo; f <= hi; ++f) {
    const WorldPose pose = forwardKinematics(skeleton, motion.posture(skeleton, f));
    for (std::size_t l = 0; l < legs.size(); ++l) ankle[l].push_back(pose.jointPositions[legs[l].ankle]);
  }
  const auto at = [&](std::size_t l, int f) -> const Eigen::Vector3d& { return ankle[l][f - lo]; };
  for (std::size_t l = 0; l < legs.size(); ++l) {
    // Each ankle's own floor: a foot standing on its toes holds its ankle higher than a flat
    // one, and is planted all the same (the foot-skate metric reads each ankle the same way).
    double floor = std::numeric_limits<double>::max();
    for (int f = lo; f <= hi; ++f) {
      if (known(f)) floor = std::min(floor, at(l, f).y());
    }
    // Horizontal speed at f, heights per second, from a neighbour on the same side of the gap
    // (a known frame is never compared with a fill frame); none when f has no such neighbour.
    const auto speed = [&](int f) -> std::optional<double> {
      int other = -1;
      if (f <= gap.before) other = f - 1 >= lo ? f - 1 : -1;
      else if (f >= gap.after) other = f + 1 <= hi ? f + 1 : (f - 1 >= gap.after ? f - 1 : -1);
      else other = f - 1;
      if (other < 0) return std::nullopt;
      return horizontal(at(l, f) - at(l, other)) * fps / height;
    };
    std::vector<char> contact(static_cast<std::size_t>(gap.after - gap.before + 1), 0);
    for (int f = gap.before; f <= gap.after; ++f) {
      const bool low = (at(l, f).y() - floor) / height <= options.contactHeight;
      const std::optional<double> v = speed(f);
      const double bound = known(f) ? options.contactSpeed : options.fillSpeed;
      contact[static_cast<std::size_t>(f - gap.before)] = low && (!v || *v <= bound);
    }

    // A break in contact shorter than mergeSeconds is the fill's foot brushing the contact
    // thresholds, not a step: the plants on either side are one.
    const int merge = static_cast<int>(std::lround(options.mergeSeconds * fps));
    for (std::size_t i = 0, last = contact.size(); i < contact.size(); ++i) {
      if (!contact[i]) continue;
      if (last < i && i - last - 1 <= static_cast<std::size_t>(merge)) {
        std::fill(contact.begin() + static_cast<std::ptrdiff_t>(last), contact.begin() + static_cast<std::ptrdiff_t>(i), 1);
      }
      last = i;
    }
    // Where each gap frame's ankle should be, for the frames a plant holds.
    const double release = options.releaseDistance * height;
    std::vector<std::optional<Eigen::Vector3d>> anchor(contact.size());
    for (int s = gap.before; s <= gap.after;) {
      if (!contact[static_cast<std::size_t>(s - gap.before)]) {
        ++s;
        continue;
      }
      int e = s;
      while (e + 1 <= gap.after && contact[static_cast<std::size_t>(e + 1 - gap.before)]) ++e;
      const bool fromStart = s == gap.before;
      const bool toEnd = e == gap.after;
      // Holds the frames from `first` towards `last` (either way) on p while the fill keeps the
      // foot within releaseDistance of it: a body that moves further away steps off the plant
      // rather than stretch or cross its legs to keep the foot there.
      const auto holdRun = [&](int first, int last, const Eigen::Vector3d& p) {
        const int step = last >= first ? 1 : -1;
        int held = 0;
        for (int f = first; f != last + step; f += step) {
          if (!known(f) && horizontal(p - at(l, f)) > release) break;
          anchor[static_cast<std::size_t>(f - gap.before)] = p;
          ++held;
        }
        return held;
      };
      const auto hold = [&](int first, int last, const Eigen::Vector3d& p) {
        if (holdRun(first, last, p) > 0) ++result.plants;
      };
      if (fromStart && toEnd) {
        const Eigen::Vector3d a = at(l, gap.before);
        const Eigen::Vector3d b = at(l, gap.after);
        if (horizontal(b - a) / height <= options.stepTolerance) {
          // One plant, the foot creeping from a to b as the ends have it.
          const int mid = (s + e) / 2;
          for (int f = s; f <= mid; ++f) {
            const Eigen::Vector3d p = a + gap.weight(f) * (b - a);
            if (!known(f) && horizontal(p - at(l, f)) > release) break;
            anchor[static_cast<std::size_t>(f - gap.before)] = p;
          }
          for (int f = e; f > mid; --f) {
            const Eigen::Vector3d p = a + gap.weight(f) * (b - a);
            if (!known(f) && horizontal(p - at(l, f)) > release) break;
            anchor[static_cast<std::size_t>(f - gap.before)] = p;
          }
          ++result.plants;
        } else {
          // The foot is low all through but must get from a to b: it stays on a for the first
          // third, steps across the middle third and stays on b for the last.
          const int span = e - s;
          hold(s, s + span / 3, a);
          hold(e, e - span / 3, b);
        }
      } else if (fromStart) {
        hold(s, e, at(l, gap.before));
      } else if (toEnd) {
        hold(e, s, at(l, gap.after));
      } else {
        // Held both ways from the run's middle, where the fill's own foot is.
        const int mid = (s + e) / 2;
        const int held = holdRun(mid, s, at(l, mid)) + (mid < e ? holdRun(mid + 1, e, at(l, mid)) : 0);
        if (held > 0) ++result.plants;
      }
      s = e + 1;
    }

    // Offsets from the fill's ankle: a plant's where it holds, zero at the known ends, eased
    // between them.
    std::vector<std::optional<Eigen::Vector3d>> offset(contact.size());
    offset.front() = Eigen::Vector3d::Zero();
    offset.back() = Eigen::Vector3d::Zero();
    for (int f = gap.before + 1; f < gap.after; ++f) {
      const auto& a = anchor[static_cast<std::size_t>(f - gap.before)];
      if (a) offset[static_cast<std::size_t>(f - gap.before)] = *a - at(l, f);
    }
    int previous = gap.before;
    for (int f = gap.before + 1; f <= gap.after; ++f) {
      if (!offset[static_cast<std::size_t>(f - gap.before)]) continue;
      const Eigen::Vector3d from = *offset[static_cast<std::size_t>(previous - gap.before)];
      const Eigen::Vector3d to = *offset[static_cast<std::size_t>(f - gap.before)];
      for (int g = previous + 1; g < f; ++g) {
        const double t = static_cast<double>(g - previous) / static_cast<double>(f - previous);
        offset[static_cast<std::size_t>(g - gap.before)] = from + smoothstep(t) * (to - from);
      }
      previous = f;
    }

    for (int f = gap.before + 1; f < gap.after; ++f) {
      const Eigen::Vector3d& o = *offset[static_cast<std::size_t>(f - gap.before)];
      if (o.norm() < 1e-12 * height) continue;
      Posture posture = motion.posture(skeleton, f);
      if (solveLegIk(skeleton, legs[l], at(l, f) + o, posture)) {
        motion.setPosture(f, posture);
        if (anchor[static_cast<std::size_t>(f - gap.before)]) ++result.lockedFrames;
      }
    }
  }
  return result;
}

}  // namespace chaoreo
