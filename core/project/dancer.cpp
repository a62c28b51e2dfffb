#include "core/project/dancer.h"

#include <fmt/format.h>

#include <cctype>
#include <string>

namespace chaoreo {

bool isDancerColor(const std::string& color) {
  if (color.size() != 7 || color[0] != '#') return false;
  for (std::size_t i = 1; i < color.size(); ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(color[i]))) return false;
  }
  return true;
}

std::optional<std::array<float, 3>> dancerRgb(const std::string& color) {
  if (!isDancerColor(color)) return std::nullopt;
  std::array<float, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c) {
    const int value = std::stoi(color.substr(1 + 2 * c, 2), nullptr, 16);
    rgb[c] = static_cast<float>(value) / 255.0f;
  }
  return rgb;
}

std::optional<std::string> dancerProblem(const ProjectDancer& dancer) {
  if (dancer.name.size() > kMaxDancerNameLength) {
    return fmt::format("name is {} bytes long (at most {})", dancer.name.size(),
                       kMaxDancerNameLength);
  }
  if (!dancer.color.empty() && !isDancerColor(dancer.color)) {
    return fmt::format("color = '{}' is not a colour of the form #rrggbb", dancer.color);
  }
  return std::nullopt;
}

}  // namespace chaoreo
