#include "core/motion/channel.h"

#include <array>

namespace chaoreo {

namespace {
constexpr std::array<std::string_view, 6> kNames = {"Xposition", "Yposition", "Zposition",
                                                     "Xrotation", "Yrotation", "Zrotation"};
}

std::string_view channelName(Channel c) { return kNames[static_cast<std::size_t>(c)]; }

std::optional<Channel> parseChannel(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

std::string rotationOrderName(std::span<const Channel> channels) {
  std::string order;
  for (Channel c : channels) {
    if (isRotation(c)) order.push_back(static_cast<char>('X' + axisOf(c)));
  }
  return order;
}

}  // namespace chaoreo
