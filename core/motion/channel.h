#pragma once
// One BVH-style animation channel: a translation or an Euler rotation about one axis.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace chaoreo {

enum class Channel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

constexpr bool isPosition(Channel c) { return c <= Channel::Zposition; }
constexpr bool isRotation(Channel c) { return c >= Channel::Xrotation; }
// 0, 1 or 2 for X, Y, Z.
constexpr int axisOf(Channel c) { return static_cast<int>(c) % 3; }

std::string_view channelName(Channel c);
// Parses "Xposition", "Zrotation", ... (case-sensitive, as BVH writes them); nullopt otherwise.
std::optional<Channel> parseChannel(std::string_view name);

// "ZXY" etc.: the rotation channels of a joint in the order they appear. Empty if none.
std::string rotationOrderName(std::span<const Channel> channels);

}  // namespace chaoreo
