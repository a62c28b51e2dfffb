#pragma once
// The continuous chaotic flows a variation follows: Rössler and Lorenz, with the parameter
// sets the literature uses. Three parameters each, so one small value type holds either.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace chaoreo {

enum class ChaoticSystemKind { Rossler, Lorenz };

std::string_view chaoticSystemName(ChaoticSystemKind kind);  // "rossler" | "lorenz"
std::optional<ChaoticSystemKind> chaoticSystemFromName(std::string_view name);

// Rössler: x' = -y - z, y' = x + a y, z' = b + z (x - c)  (parameters a, b, c).
// Lorenz:  x' = s (y - x), y' = x (r - z) - y, z' = x y - q z  (parameters s, r, q).
struct ChaoticSystem {
  ChaoticSystemKind kind = ChaoticSystemKind::Rossler;
  std::array<double, 3> parameters = {0.398, 2.0, 4.0};

  // The time derivative at `state`.
  Eigen::Vector3d derivative(const Eigen::Vector3d& state) const;
};

// The two flows as inline functions, so the integrator's inner loop can inline them.
inline Eigen::Vector3d rosslerFlow(const std::array<double, 3>& p, const Eigen::Vector3d& s) {
  return {-s.y() - s.z(), s.x() + p[0] * s.y(), p[1] + s.z() * (s.x() - p[2])};
}
inline Eigen::Vector3d lorenzFlow(const std::array<double, 3>& p, const Eigen::Vector3d& s) {
  return {p[0] * (s.y() - s.x()), s.x() * (p[1] - s.z()) - s.y(), s.x() * s.y() - p[2] * s.z()};
}

// Rössler a = 0.398, b = 2, c = 4: the values usually quoted for Bradley & Stuart (1998).
ChaoticSystem rosslerBradleyStuart();
// Rössler a = 0.2, b = 0.2, c = 5.7: the classic spiral attractor.
ChaoticSystem rosslerClassic();
// Lorenz s = 10, r = 28, q = 8/3: the classic butterfly (Dabby 1996 used Lorenz).
ChaoticSystem lorenzClassic();

// Preset by name for `kind`: Rössler "bradley-stuart" (default) or "classic"; Lorenz "classic".
// nullopt when the name is not a preset of that system.
std::optional<ChaoticSystem> chaoticSystemPreset(ChaoticSystemKind kind, std::string_view preset);
// The preset used when the user names none.
ChaoticSystem defaultChaoticSystem(ChaoticSystemKind kind);

}  // namespace chaoreo
