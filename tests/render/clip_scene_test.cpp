// The colours of the viewer's dancers and onion skins: each reads as its own thing at a glance
// (issue 18: the partner's cyan was taken for one more blue ghost).

#include "render/clip_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace chaoreo {
namespace {

// Hue in degrees, 0..360 (HSV).
double hue(const glm::vec3& c) {
  const double hi = std::max({c.r, c.g, c.b});
  const double lo = std::min({c.r, c.g, c.b});
  if (hi - lo < 1e-6) return 0.0;
  double h = 0.0;
  if (hi == c.r) {
    h = 60.0 * std::fmod((c.g - c.b) / (hi - lo), 6.0);
  } else if (hi == c.g) {
    h = 60.0 * ((c.b - c.r) / (hi - lo) + 2.0);
  } else {
    h = 60.0 * ((c.r - c.g) / (hi - lo) + 4.0);
  }
  return h < 0.0 ? h + 360.0 : h;
}

double hueDistance(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

TEST(ClipSceneColors, DancersAndGhostsAreFortyDegreesOfHueApart) {
  const std::vector<std::pair<std::string, glm::vec3>> colors = {{"dancer 1", characterColor(0)},
                                                                 {"dancer 2", characterColor(1)},
                                                                 {"dancer 3", characterColor(2)},
                                                                 {"past ghost", kPastGhost},
                                                                 {"future ghost", kFutureGhost}};
  for (std::size_t i = 0; i < colors.size(); ++i) {
    for (std::size_t j = i + 1; j < colors.size(); ++j) {
      EXPECT_GE(hueDistance(hue(colors[i].second), hue(colors[j].second)), 40.0)
          << colors[i].first << " (" << hue(colors[i].second) << "°) vs " << colors[j].first << " ("
          << hue(colors[j].second) << "°)";
    }
  }
}

}  // namespace
}  // namespace chaoreo
