#include "core/grammar/rotation_distance.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {

double rotationDistance(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  return 1.0 - std::min(1.0, std::abs(p.dot(q)));
}

double geodesicAngle(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  return 2.0 * std::acos(std::min(1.0, std::abs(p.dot(q))));
}

Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond c = q.normalized();
  const Eigen::Vector4d& v = c.coeffs();  // x, y, z, w
  bool flip = v.w() < 0;
  if (v.w() == 0) {
    for (int i = 0; i < 3; ++i) {
      if (v[i] != 0) {
        flip = v[i] < 0;
        break;
      }
    }
  }
  if (flip) c.coeffs() = -c.coeffs();
  return c;
}

}  // namespace chaoreo
