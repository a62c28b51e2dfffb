// render/playblast.h and render/body_framing.h without drawing: which clip frame each video
// frame shows, what a job refuses, and how the camera follows the dancer.

#include "render/playblast.h"

#include <QTest>
#include <cmath>

#include "core/io/bvh_import.h"
#include "render/body_framing.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"

using namespace chaoreo;

class PlayblastTest : public QObject {
  Q_OBJECT

 private slots:
  void videoFramesSampleTheClipAtTheVideoRate() {
    const Clip clip = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
    const ClipExtent extent = measureClipExtent(clip);
    PlayblastJob job;
    job.clips = {{&clip, &extent}};
    job.output = "out.mp4";
    job.firstFrame = 240;
    job.lastFrame = 479;  // 240 frames at 120 fps: 2 s
    job.video.fps = 30.0;
    QVERIFY2(job.validate().empty(), job.validate().c_str());
    QCOMPARE(job.videoFrameCount(), 60);
    QCOMPARE(job.clipFrameAt(0), 240);
    QCOMPARE(job.clipFrameAt(1), 244);  // every fourth frame
    QCOMPARE(job.clipFrameAt(59), 476);
    job.video.fps = 24.0;
    QCOMPARE(job.videoFrameCount(), 48);
    QCOMPARE(job.clipFrameAt(47), 475);
    // The editor's own frame time wins over the header's (a corrected capture rate).
    job.frameTime = 1.0 / 60.0;
    QCOMPARE(job.videoFrameCount(), 96);
    QCOMPARE(job.clipFrameAt(1), 242);
  }

  void badJobsAreRefusedWithTheReason() {
    const Clip clip = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
    const ClipExtent extent = measureClipExtent(clip);
    PlayblastJob job;
    QCOMPARE(QString::fromStdString(job.validate()), QString("no clip to render"));
    job.clips = {{&clip, &extent}};
    job.output = "out.mp4";
    job.firstFrame = 100;
    job.lastFrame = 99999;
    QVERIFY(QString::fromStdString(job.validate()).contains("outside the clip's frames"));
    job.lastFrame = 200;
    job.video.width = 1279;
    QVERIFY(QString::fromStdString(job.validate()).contains("odd"));
  }

  void theCameraStartsFramedAndSlidesWithTheSmoothedRoot() {
    OrbitCamera framed;
    framed.setTarget({1.0f, 0.9f, 2.0f});
    framed.setDistance(4.0f);
    // The root walks along x, swaying in z by ±0.1 every other frame, and jumps in y.
    std::vector<glm::vec3> path;
    for (int f = 0; f < 200; ++f) {
      path.emplace_back(0.01f * f, f == 100 ? 2.0f : 1.0f, f % 2 ? 0.1f : -0.1f);
    }
    const FollowCamera follow(framed, path, 50, 10);
    const OrbitCamera start = follow.at(50);
    QCOMPARE(start.target(), framed.target());  // the first frame is the viewer's framing
    QCOMPARE(start.distance(), framed.distance());
    const OrbitCamera later = follow.at(100);
    QVERIFY(std::abs(later.target().x - (1.0f + 0.5f)) < 1e-4f);      // walked 0.5 in x
    QCOMPARE(later.target().y, framed.target().y);                    // the jump is not followed
    QVERIFY(std::abs(later.target().z - framed.target().z) < 0.02f);  // the sway averages out
    QCOMPARE(later.yawDegrees(), framed.yawDegrees());
    const FollowCamera fixed(framed, {}, 50, 0);
    QCOMPARE(fixed.at(150).target(), framed.target());
  }

  void framingPutsTheWholeBodyInView() {
    const Clip clip = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
    const ClipExtent extent = measureClipExtent(clip);
    const RenderScene scene = buildClipScene({{&clip, &extent}}, 300, clip.motion.frameTime(), {});
    OrbitCamera camera;
    QVERIFY(frameBodies(camera, scene, 16.0f / 9.0f));
    const glm::ivec2 viewport(1280, 720);
    for (const glm::vec3& joint : scene.characters.front().pose.joints) {
      const glm::vec3 p = camera.project(joint, viewport);
      QVERIFY(p.x >= 0 && p.x <= viewport.x && p.y >= 0 && p.y <= viewport.y);
    }
    QVERIFY(!frameBodies(camera, RenderScene{}, 1.0f));
  }
};

CHAOREO_GUI_TEST_MAIN(PlayblastTest)
#include "playblast_test.moc"
