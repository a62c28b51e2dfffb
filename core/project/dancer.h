#pragma once
// Who dances a take: the name and colour the dancer gives it (the viewer draws the body in that
// colour and names her in its caption; a video shows the same). Kept per clip in the project;
// empty fields mean "as the editor chooses" (the clip's name, the colour of her role on screen).

#include <array>
#include <optional>
#include <string>

namespace chaoreo {

struct ProjectDancer {
  std::string name;   // "" : the clip's name
  std::string color;  // "#rrggbb" (lower or upper case hex), "" : the role's colour

  bool operator==(const ProjectDancer&) const = default;
};

// The longest dancer name kept (a caption line, not a document).
inline constexpr std::size_t kMaxDancerNameLength = 200;

// True for "#rrggbb" with six hex digits.
bool isDancerColor(const std::string& color);

// The colour as red, green, blue in [0, 1]; none for "" or anything but #rrggbb.
std::optional<std::array<float, 3>> dancerRgb(const std::string& color);

// Why `dancer` cannot be saved ("color = 'red' is not #rrggbb"), or none.
std::optional<std::string> dancerProblem(const ProjectDancer& dancer);

}  // namespace chaoreo
