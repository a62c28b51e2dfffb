#include "core/motion/euler.h"

#include <cmath>
#include <numbers>

namespace chaoreo {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The multiple of 360 added to `angle` that brings it closest to `target`.
double unwrapNear(double angle, double target) {
  return angle + 360.0 * std::round((target - angle) / 360.0);
}
}  // namespace

Eigen::Quaterniond axisRotation(int axis, double degrees) {
  const double half = 0.5 * degrees * kDegToRad;
  const double s = std::sin(half);
  Eigen::Quaterniond q(std::cos(half), 0, 0, 0);
  q.coeffs()[axis] = s;  // coeffs() is (x, y, z, w)
  return q;
}

Eigen::Quaterniond eulerToQuaternion(std::span<const int> axes, std::span<const double> degrees) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t i = 0; i < axes.size(); ++i) q = q * axisRotation(axes[i], degrees[i]);
  return q;
}

std::array<double, 3> quaternionToEuler(const Eigen::Quaterniond& q, std::span<const int, 3> axes,
                                        const std::array<double, 3>& near) {
  // Intrinsic a-b-c equals the matrix product R_a R_b R_c. Eigen's eulerAngles(a, b, c)
  // returns exactly that decomposition (first angle in [0, pi], others in [-pi, pi]).
  const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
  const Eigen::Vector3d e = m.eulerAngles(axes[0], axes[1], axes[2]) * kRadToDeg;
  // The other solution of a Tait-Bryan decomposition: (a + 180, 180 - b, c + 180).
  // Eigen uses the same axis-permutation sign for both forms, so for odd permutations the
  // middle angle flips as (-180 - b); we check both and keep the one that reproduces q.
  std::array<std::array<double, 3>, 3> candidates = {{
      {e[0], e[1], e[2]},
      {e[0] + 180.0, 180.0 - e[1], e[2] + 180.0},
      {e[0] + 180.0, -180.0 - e[1], e[2] + 180.0},
  }};
  std::array<double, 3> best = candidates[0];
  double bestDistance = INFINITY;
  for (auto& c : candidates) {
    for (int i = 0; i < 3; ++i) c[i] = unwrapNear(c[i], near[i]);
    const Eigen::Quaterniond back = eulerToQuaternion(axes, c);
    if (std::abs(std::abs(back.dot(q.normalized())) - 1.0) > 1e-9) continue;  // not a solution
    const double d = std::abs(c[0] - near[0]) + std::abs(c[1] - near[1]) + std::abs(c[2] - near[2]);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace chaoreo
