// buildBatches: what one frame submits, checked on scenes built by hand (no OpenGL needed).

#include "render/render_batches.h"

#include <gtest/gtest.h>

namespace chaoreo {
namespace {

// A stick figure of three joints in a vertical line: two bones of 0.5 and 0.4.
BodyPose stick(const glm::vec3& at) {
  BodyPose pose;
  pose.joints = {at, at + glm::vec3(0, 0.5f, 0), at + glm::vec3(0, 0.9f, 0)};
  pose.bones = {{pose.joints[0], pose.joints[1]}, {pose.joints[1], pose.joints[2]}};
  pose.jointScale = {1.0f, 1.0f, 0.5f};
  return pose;
}

RenderScene twoCharacters() {
  RenderScene scene;
  scene.bodyHeight = 1.0f;
  for (float x : {0.0f, 2.0f}) {
    CharacterView c;
    c.pose = stick({x, 0, 0});
    scene.characters.push_back(c);
  }
  return scene;
}

TEST(RenderBatches, EmptySceneSubmitsNothing) {
  const RenderBatches b = buildBatches(RenderScene{});
  EXPECT_EQ(b.instanceCount(), 0);
  EXPECT_EQ(b.bones.count, 0);
  EXPECT_EQ(b.ghostBones.count, 0);
}

TEST(RenderBatches, OneSolidPerBoneAndJointOneShadowPerBone) {
  const RenderBatches b = buildBatches(twoCharacters());
  EXPECT_EQ(b.bones.first, 0);
  EXPECT_EQ(b.bones.count, 4);
  EXPECT_EQ(b.joints.first, 4);
  EXPECT_EQ(b.joints.count, 6);
  EXPECT_EQ(b.solids.size(), 10u);
  EXPECT_EQ(b.shadows.count, 4);
  EXPECT_EQ(b.capsules.size(), 4u);
  EXPECT_EQ(b.instanceCount(), 14);
}

TEST(RenderBatches, ABoneSpansItsSegment) {
  const RenderBatches b = buildBatches(twoCharacters());
  // The second character's first bone starts at its root and is scaled to its length.
  const SolidInstance& bone = b.solids[static_cast<std::size_t>(b.bones.first + 2)];
  EXPECT_FLOAT_EQ(bone.translation[0], 2.0f);
  EXPECT_NEAR(bone.scale[1], 0.5f, 1e-6);
  // The mesh's +Y is already along +Y: the identity rotation.
  EXPECT_NEAR(bone.rotation[3], 1.0f, 1e-6);
  // Thick bones are capped at 2.6% of the body height.
  EXPECT_NEAR(bone.scale[0], BodyProportions::boneRadius, 1e-6);
}

TEST(RenderBatches, JointSizeFollowsScaleAndHighlight) {
  RenderScene scene = twoCharacters();
  scene.characters[0].highlightedJoint = 1;
  const RenderBatches b = buildBatches(scene);
  const auto joint = [&](int i) { return b.solids[static_cast<std::size_t>(b.joints.first + i)]; };
  const float r = BodyProportions::jointRadius;
  EXPECT_NEAR(joint(0).scale[0], r, 1e-6);
  EXPECT_NEAR(joint(1).scale[0], r * 1.9f, 1e-6);  // picked: larger, highlight colour
  EXPECT_NEAR(joint(1).color[0], 1.0f, 1e-6);
  EXPECT_NEAR(joint(2).scale[0], r * 0.5f, 1e-6);  // the short bone's end
  EXPECT_NEAR(joint(3).scale[0], r, 1e-6);         // the other character is not picked
}

TEST(RenderBatches, NoShadowsWhenTurnedOff) {
  RenderScene scene = twoCharacters();
  scene.showShadows = false;
  const RenderBatches b = buildBatches(scene);
  EXPECT_EQ(b.shadows.count, 0);
  EXPECT_TRUE(b.capsules.empty());
}

TEST(RenderBatches, TrailSplitsAtTheCurrentFrameAndSkipsStills) {
  RenderScene scene;
  CharacterView c;
  c.trail = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  c.trailCurrent = 3;
  scene.characters.push_back(c);
  const RenderBatches b = buildBatches(scene);
  EXPECT_EQ(b.trailPast.count, 2);   // 0→1 and 1→2 (the still step 1→1 is left out)
  EXPECT_EQ(b.trailAhead.count, 1);  // 2→3
  EXPECT_EQ(b.trailAhead.first, b.trailPast.first + b.trailPast.count);
  const CapsuleInstance& past = b.capsules[static_cast<std::size_t>(b.trailPast.first)];
  const CapsuleInstance& ahead = b.capsules[static_cast<std::size_t>(b.trailAhead.first)];
  EXPECT_GT(past.color[3], ahead.color[3]);  // the danced path is brighter
  EXPECT_EQ(past.shape[2], 0.0f);            // square ends: translucent pieces do not overlap
}

TEST(RenderBatches, GhostsAreBonesOnlyWithoutShortBones) {
  RenderScene scene = twoCharacters();
  scene.showShadows = false;
  GhostPose ghost;
  ghost.pose = stick({0, 0, 1});
  ghost.pose.bones.push_back({ghost.pose.joints[2], ghost.pose.joints[2] + glm::vec3(0.01f, 0, 0)});
  ghost.color = {0.5f, 0.5f, 0.5f, 0.3f};
  scene.characters[0].ghosts = {ghost, ghost};
  const RenderBatches b = buildBatches(scene);
  EXPECT_EQ(b.ghostBones.count, 4);  // two bones each; the 1 cm finger is left out
  EXPECT_EQ(b.joints.count, 6);      // ghosts add no joint spheres
  const CapsuleInstance& g = b.capsules[static_cast<std::size_t>(b.ghostBones.first)];
  EXPECT_NEAR(g.color[3], 0.3f, 1e-6);
  EXPECT_GT(g.shape[0], g.shape[1]);  // thicker at the parent
  EXPECT_FLOAT_EQ(g.from[2], 1.0f);   // where the ghost stands, not the live body
  EXPECT_FLOAT_EQ(g.to[1], 0.5f);
}

TEST(RenderBatches, ASeeThroughPartnerIsAWiderTranslucentShellNotASolid) {
  RenderScene scene = twoCharacters();
  scene.showShadows = false;
  // The partner stands exactly where the first dancer does (a variation on its own take).
  scene.characters[1].pose = scene.characters[0].pose;
  scene.characters[1].seeThrough = true;
  scene.characters[1].highlightedJoint = 1;
  const RenderBatches b = buildBatches(scene);
  EXPECT_EQ(b.bones.count, 2);        // the first dancer's solid bones only
  EXPECT_EQ(b.joints.count, 3 + 1);   // hers, and the partner's picked joint
  ASSERT_EQ(b.shellBones.count, 2);   // the partner's two bones, as shells
  const SolidInstance& solid = b.solids[static_cast<std::size_t>(b.bones.first)];
  const CapsuleInstance& shell = b.capsules[static_cast<std::size_t>(b.shellBones.first)];
  EXPECT_GT(shell.shape[0], solid.scale[0]);  // wider than the body it surrounds: it shows
  EXPECT_GT(shell.color[3], 0.2f);
  EXPECT_LT(shell.color[3], 1.0f);  // the body inside shows through
}

TEST(RenderBatches, RebuildingReusesAndReplaces) {
  RenderBatches b;
  buildBatches(twoCharacters(), b);
  RenderScene one = twoCharacters();
  one.characters.pop_back();
  buildBatches(one, b);
  EXPECT_EQ(b.bones.count, 2);
  EXPECT_EQ(b.solids.size(), 5u);
  EXPECT_EQ(b.capsules.size(), 2u);
}

}  // namespace
}  // namespace chaoreo
