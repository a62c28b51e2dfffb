#include "core/chaos/chaotic_system.h"

#include "core/util/enum_names.h"

namespace chaoreo {

namespace {
constexpr EnumName<ChaoticSystemKind> kSystemNames[] = {{ChaoticSystemKind::Rossler, "rossler"},
                                                        {ChaoticSystemKind::Lorenz, "lorenz"}};
}  // namespace

// Falls back to "lorenz", as the two-way choice it replaced did for anything not Rössler.
std::string_view chaoticSystemName(ChaoticSystemKind kind) {
  return enumName(kSystemNames, kind, "lorenz");
}

std::optional<ChaoticSystemKind> chaoticSystemFromName(std::string_view name) {
  return enumFromName(kSystemNames, name);
}

Eigen::Vector3d ChaoticSystem::derivative(const Eigen::Vector3d& s) const {
  return kind == ChaoticSystemKind::Rossler ? rosslerFlow(parameters, s)
                                            : lorenzFlow(parameters, s);
}

ChaoticSystem rosslerBradleyStuart() {
  return {ChaoticSystemKind::Rossler, {0.398, 2.0, 4.0}};
}
ChaoticSystem rosslerClassic() {
  return {ChaoticSystemKind::Rossler, {0.2, 0.2, 5.7}};
}
ChaoticSystem lorenzClassic() {
  return {ChaoticSystemKind::Lorenz, {10.0, 28.0, 8.0 / 3.0}};
}

std::optional<ChaoticSystem> chaoticSystemPreset(ChaoticSystemKind kind, std::string_view preset) {
  if (kind == ChaoticSystemKind::Rossler) {
    if (preset == "bradley-stuart") return rosslerBradleyStuart();
    if (preset == "classic") return rosslerClassic();
    return std::nullopt;
  }
  if (preset == "classic") return lorenzClassic();
  return std::nullopt;
}

ChaoticSystem defaultChaoticSystem(ChaoticSystemKind kind) {
  return kind == ChaoticSystemKind::Rossler ? rosslerBradleyStuart() : lorenzClassic();
}

}  // namespace chaoreo
