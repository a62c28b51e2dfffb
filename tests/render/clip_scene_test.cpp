// The colours of the viewer's dancers and onion skins: each reads as its own thing at a glance
// (issue 18: the partner's cyan was taken for one more blue ghost).

#include "render/clip_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"

namespace chaoreo {
namespace {

// A two-bone figure standing still for three frames.
Clip stillFigure() {
  const char* text =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n JOINT Chest\n {\n  OFFSET 0 50 0\n  CHANNELS 3 "
      "Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 40 0\n  }\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.033333\n"
      "0 90 0 0 0 0 0 0 0\n0 90 0 0 0 0 0 0 0\n0 90 0 0 0 0 0 0 0\n";
  return clipFromBvh(parseBvh(text, "still.bvh"));
}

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

TEST(ClipScene, APartnerSharingTheSpaceIsSeeThroughAndOneBesideIsSolid) {
  const Clip clip = stillFigure();
  const ClipExtent extent = measureClipExtent(clip);
  const std::vector<SceneClip> clips = {{&clip, &extent}, {&clip, &extent}};
  SceneLook look;
  look.sideBySide = false;  // a variation over its own take: the bodies coincide
  RenderScene shared = buildClipScene(clips, 0, clip.motion.frameTime(), look);
  ASSERT_EQ(shared.characters.size(), 2u);
  EXPECT_FALSE(shared.characters[0].seeThrough);
  EXPECT_TRUE(shared.characters[1].seeThrough);
  EXPECT_EQ(shared.characters[0].pose.joints[1], shared.characters[1].pose.joints[1]);
  look.sideBySide = true;
  const RenderScene beside = buildClipScene(clips, 0, clip.motion.frameTime(), look);
  EXPECT_FALSE(beside.characters[1].seeThrough);
}

TEST(ClipScene, ADancerDrawnInHerOwnColourOrHerPlaces) {
  const Clip clip = stillFigure();
  const ClipExtent extent = measureClipExtent(clip);
  std::vector<SceneClip> clips = {{&clip, &extent}, {&clip, &extent}};
  clips[1].color = glm::vec3(0.1f, 0.8f, 0.3f);
  const RenderScene scene = buildClipScene(clips, 0, clip.motion.frameTime(), SceneLook{});
  EXPECT_EQ(scene.characters[0].color, characterColor(0));
  EXPECT_EQ(scene.characters[1].color, glm::vec3(0.1f, 0.8f, 0.3f));
}

}  // namespace
}  // namespace chaoreo
