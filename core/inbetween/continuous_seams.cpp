#include "core/inbetween/continuous_seams.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace chaoreo {

namespace {

Eigen::Vector3d logOf(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond u = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  const double s = u.vec().norm();
  if (s < 1e-12) return 2.0 * u.vec();
  return 2.0 * std::atan2(s, u.w()) / s * u.vec();
}

Eigen::Quaterniond expOf(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

// Per-frame rotation from a to b in the parent's frame (b = delta * a).
Eigen::Vector3d rotationStep(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return logOf(b * a.conjugate());
}

}  // namespace

double seamProfile(double t, double span, double decay) {
  if (span <= 0.0) return 0.0;
  const double taper = 1.0 - t / span;
  return t * std::exp(-decay * t) * taper * taper;
}

void applyContinuousSeams(Motion& motion, const Gap& gap, const SeamOptions& options) {
  if (gap.before < 0 || gap.after <= gap.before || gap.after >= motion.frameCount()) {
    throw std::invalid_argument("applyContinuousSeams: the gap lies outside the motion");
  }
  if (options.halfLifeSeconds <= 0.0 || gap.length() < 1) return;
  const double frameTime = motion.frameTime() > 0.0 ? motion.frameTime() : 1.0 / 30.0;
  const double decay =
      2.0 * std::numbers::ln2 / (options.halfLifeSeconds / frameTime);  // per frame
  const double span = gap.after - gap.before;
  const bool startSeam = gap.before > 0;
  const bool endSeam = gap.after + 1 < motion.frameCount();
  if (!startSeam && !endSeam) return;
  const int b = gap.before;
  const int a = gap.after;
  // offset(t) = c_s p(t) + c_e p(span - t), with c_s and c_e chosen so that the fill's first
  // frame step equals the context's before the gap and its last the context's after it: the
  // discrete velocity is continuous, not only the continuous profile's slope. A one-frame gap
  // has one value to set: it matches the start.
  const double p1 = seamProfile(1.0, span, decay);
  const double q = seamProfile(span - 1.0, span, decay);
  const double det = p1 * p1 - q * q;
  const auto offsetAt = [&](double t, const Eigen::Vector3d& start, const Eigen::Vector3d& end) {
    if (std::abs(det) < 1e-12) return Eigen::Vector3d(startSeam ? start : Eigen::Vector3d(-end));
    const Eigen::Vector3d cs = (p1 * start + q * end) / det;
    const Eigen::Vector3d ce = (-p1 * end - q * start) / det;
    return Eigen::Vector3d(cs * seamProfile(t, span, decay) +
                           ce * seamProfile(span - t, span, decay));
  };
  for (int j = 0; j < motion.jointCount(); ++j) {
    auto r = motion.rotations(j);
    Eigen::Vector3d startMismatch = Eigen::Vector3d::Zero();
    Eigen::Vector3d endMismatch = Eigen::Vector3d::Zero();
    if (startSeam) startMismatch = rotationStep(r[b - 1], r[b]) - rotationStep(r[b], r[b + 1]);
    if (endSeam) endMismatch = rotationStep(r[a], r[a + 1]) - rotationStep(r[a - 1], r[a]);
    for (int f = b + 1; f < a; ++f) {
      const double t = f - b;
      r[f] = (expOf(offsetAt(t, startMismatch, endMismatch)) * r[f]).normalized();
    }
    if (!motion.hasTranslation(j)) continue;
    auto p = motion.translations(j);
    Eigen::Vector3d startStep = Eigen::Vector3d::Zero();
    Eigen::Vector3d endStep = Eigen::Vector3d::Zero();
    if (startSeam) startStep = (p[b] - p[b - 1]) - (p[b + 1] - p[b]);
    if (endSeam) endStep = (p[a + 1] - p[a]) - (p[a] - p[a - 1]);
    for (int f = b + 1; f < a; ++f) {
      const double t = f - b;
      p[f] += offsetAt(t, startStep, endStep);
    }
  }
}

}  // namespace chaoreo
