// The scene the viewer draws is the model's posture; camera maths and picking agree with it.
#include "ui/viewer/scene_builder.h"

#include <QTest>
#include <glm/geometric.hpp>

#include "core/io/bvh_import.h"
#include "render/joint_picking.h"
#include "render/primitive_mesh.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"

using namespace chaoreo;

namespace {

float distance(const glm::vec3& a, const Eigen::Vector3d& b) {
  return glm::length(a - glm::vec3(static_cast<float>(b.x()), static_cast<float>(b.y()),
                                   static_cast<float>(b.z())));
}

}  // namespace

class SceneBuilderTest : public QObject {
  Q_OBJECT

 private:
  Document document_;

 private slots:
  void initTestCase() {
    const auto salsa = testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh");
    document_.addClip(makeLoadedClip(loadBvh(salsa)));
    document_.addClip(
        makeLoadedClip(loadBvh(testing::corpusFile("cmu-salsa-beemsoft/61_10_scaled.bvh"))));
  }

  void drawnPostureIsTheModelsAtTheCurrentFrame() {
    const Clip& clip = *document_.clip(0).clip;
    for (int frame : {0, 433, 1196}) {
      document_.setCurrentFrame(frame);
      const RenderScene scene = buildScene(document_, ViewOptions{});
      QCOMPARE(scene.characters.size(), std::size_t{1});
      const WorldPose expected =
          forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, frame));
      const auto& joints = scene.characters[0].pose.joints;
      QCOMPARE(joints.size(), expected.jointPositions.size());
      for (std::size_t j = 0; j < joints.size(); ++j) {
        QVERIFY2(distance(joints[j], expected.jointPositions[j]) < 1e-5f,
                 qPrintable(QString("joint %1").arg(j)));
      }
    }
  }

  void onionSkinsAreThePosturesAroundTheFrame() {
    ViewOptions options;
    options.onionSkins = true;
    options.onionCount = 3;
    options.onionStep = 10;
    document_.setCurrentFrame(500);
    const RenderScene scene = buildScene(document_, options);
    const auto& ghosts = scene.characters[0].ghosts;
    QCOMPARE(ghosts.size(), std::size_t{6});
    // Farthest first: frames 470 and 530, then 480/520, then 490/510.
    const Clip& clip = *document_.clip(0).clip;
    const WorldPose at470 =
        forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 470));
    const WorldPose at510 =
        forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 510));
    QVERIFY(distance(ghosts[0].pose.joints[5], at470.jointPositions[5]) < 1e-5f);
    QVERIFY(distance(ghosts[5].pose.joints[5], at510.jointPositions[5]) < 1e-5f);
    QVERIFY(ghosts[5].color.a > ghosts[0].color.a);  // nearer ghosts are more opaque
  }

  void trailFollowsTheRootOnTheFloor() {
    document_.setCurrentFrame(600);
    const RenderScene scene = buildScene(document_, ViewOptions{});
    const auto& trail = scene.characters[0].trail;
    QVERIFY(trail.size() > 100);
    for (const auto& p : trail)
      QVERIFY(std::abs(p.y - scene.floorHeight) < 0.02f * scene.bodyHeight);
    const glm::vec3 root = scene.characters[0].pose.joints[0];
    const glm::vec3 current = trail[static_cast<std::size_t>(scene.characters[0].trailCurrent)];
    QVERIFY(glm::length(glm::vec2(root.x - current.x, root.z - current.z)) < 0.05f);
  }

  void comparedClipStandsBesideWithoutOverlap() {
    document_.setCompareClip(1);
    ViewOptions beside;
    const auto offsets = characterOffsets(document_, beside);
    QCOMPARE(offsets.size(), std::size_t{2});
    const ClipExtent& a = document_.clip(0).extent;
    const ClipExtent& b = document_.clip(1).extent;
    QVERIFY(b.boxMin.x + offsets[1].x > a.boxMax.x);
    ViewOptions together;
    together.sideBySide = false;
    QCOMPARE(characterOffsets(document_, together)[1], glm::vec3(0.0f));
    const RenderScene scene = buildScene(document_, together);
    QCOMPARE(scene.characters.size(), std::size_t{2});
    document_.setCompareClip(-1);
  }

  void pickingFindsTheJointUnderTheMouse() {
    document_.setCurrentFrame(0);
    const RenderScene scene = buildScene(document_, ViewOptions{});
    OrbitCamera camera;
    camera.frame(scene.characters[0].pose.joints[0] - glm::vec3(1.0f),
                 scene.characters[0].pose.joints[0] + glm::vec3(1.0f), 1.5f);
    const glm::ivec2 viewport(900, 600);
    const int head = *document_.clip(0).clip->skeleton.findJoint("head");
    const glm::vec3 pixel =
        camera.project(scene.characters[0].pose.joints[static_cast<std::size_t>(head)], viewport);
    const JointPick pick = pickJoint(scene, camera.rayThrough(glm::vec2(pixel), viewport));
    QCOMPARE(pick.character, 0);
    QCOMPARE(pick.joint, head);
    const JointPick miss = pickJoint(scene, camera.rayThrough(glm::vec2(5.0f, 5.0f), viewport));
    QCOMPARE(miss.joint, -1);
  }

  void cameraFramesTheBoxAndPansWithTheMouse() {
    OrbitCamera camera;
    const glm::vec3 low(-1.0f, 0.0f, -0.5f), high(1.0f, 1.8f, 0.5f);
    camera.frame(low, high, 1.6f);
    const glm::ivec2 viewport(1600, 1000);
    for (const glm::vec3& corner : {low, high, glm::vec3(low.x, high.y, high.z)}) {
      const glm::vec3 p = camera.project(corner, viewport);
      QVERIFY(p.x >= 0 && p.x <= viewport.x && p.y >= 0 && p.y <= viewport.y);
    }
    const glm::vec3 before = camera.project(camera.target(), viewport);
    camera.pan(100.0f, 0.0f, viewport.y);
    const glm::vec3 old = camera.project(low + (high - low) * 0.5f, viewport);
    QVERIFY(std::abs(old.x - (before.x + 100.0f)) < 1.0f);  // the scene follows the mouse
  }

  void meshesAreClosedAndNormalsPointOut() {
    for (const PrimitiveMesh& mesh : {makeSphere(12, 8), makeBoneSpindle(10), makeTube(6)}) {
      QVERIFY(mesh.indices.size() % 3 == 0);
      for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[i]].position;
        const glm::vec3 b = mesh.vertices[mesh.indices[i + 1]].position;
        const glm::vec3 c = mesh.vertices[mesh.indices[i + 2]].position;
        const glm::vec3 face = glm::cross(b - a, c - a);
        if (glm::length(face) < 1e-7f) continue;  // pole triangles collapse
        const glm::vec3 normal = mesh.vertices[mesh.indices[i]].normal;
        QVERIFY2(glm::dot(face, normal) > 0.0f, "triangle wound inwards");
      }
    }
  }

  void gridStepIsANiceNumber() {
    QCOMPARE(niceGridStep(1.7f), 0.5f);
    QCOMPARE(niceGridStep(170.0f), 50.0f);
    QCOMPARE(niceGridStep(68.0f), 20.0f);
  }
};

CHAOREO_GUI_TEST_MAIN(SceneBuilderTest)
#include "scene_builder_test.moc"
