// Issue 18 item 6: the camera follows the dancer by default. A salsa take travels across the
// floor; jumping far along it, pressing Home and playing keep her root inside the 3D view. A
// dancer who turns following off finds it off at the next start.

#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <glm/geometric.hpp>

#include "core/motion/forward_kinematics.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"
#include "ui/playback/playback_controller.h"
#include "ui/viewer/viewer_widget.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

QString salsaPath() {
  return testing::salsaTake("60_01_scaled.bvh");
}

// Where the drawn dancer's root lands in the view, in pixels (z: depth, 0..1 in front).
glm::vec3 rootOnScreen(MainWindow& window) {
  ViewerWidget* viewer = window.viewer();
  const glm::vec3 root = viewer->lastDrawnScene().characters.front().pose.joints.front();
  return viewer->camera().project(root, {viewer->width(), viewer->height()});
}

bool inView(MainWindow& window, const glm::vec3& p) {
  return p.x >= 0 && p.x <= window.viewer()->width() && p.y >= 0 &&
         p.y <= window.viewer()->height() && p.z > 0 && p.z < 1;
}

QString describe(int frame, const glm::vec3& p, MainWindow& window) {
  return QString("frame %1: root at (%2, %3) depth %4 in a %5x%6 view")
      .arg(frame)
      .arg(p.x)
      .arg(p.y)
      .arg(p.z)
      .arg(window.viewer()->width())
      .arg(window.viewer()->height());
}

// The frame whose root is farthest over the floor from frame 0's, and that distance.
std::pair<int, double> farthestFrame(const Clip& clip) {
  const Eigen::Vector3d start =
      forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 0))
          .jointPositions.front();
  std::pair<int, double> best{0, 0.0};
  for (int f = 0; f < clip.motion.frameCount(); f += 5) {
    const Eigen::Vector3d root =
        forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, f))
            .jointPositions.front();
    const double d = std::hypot(root.x() - start.x(), root.z() - start.z());
    if (d > best.second) best = {f, d};
  }
  return best;
}

}  // namespace

class CameraFollowTest : public QObject {
  Q_OBJECT

 private:
  testing::ScratchSettings settingsDir_{"camera_follow_test"};

 private slots:
  void initTestCase() { QVERIFY(settingsDir_.isValid()); }

  void dancerStaysInViewOnJumpHomeAndPlay() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    QVERIFY(openAndWait(window, {salsaPath()}));
    QVERIFY(window.viewer()->options().followRoot);  // on by default
    QVERIFY(window.actions().followRoot->isChecked());
    const auto [far, distance] = farthestFrame(*window.document()->activeClip()->clip);
    qInfo() << "the dancer travels" << distance << "from frame 0 by frame" << far;
    QVERIFY2(distance > 1.0, qPrintable(QString::number(distance)));  // she really travels

    QVERIFY(viewerPainted(window));
    glm::vec3 p = rootOnScreen(window);
    QVERIFY2(inView(window, p), qPrintable(describe(0, p, window)));
    const int last = window.document()->frameCount() - 1;
    for (const int frame : {far, last, far / 2}) {
      window.document()->setCurrentFrame(frame);
      QVERIFY(viewerPainted(window));
      p = rootOnScreen(window);
      QVERIFY2(inView(window, p), qPrintable(describe(frame, p, window)));
    }
    // Home from the far end of the floor.
    window.document()->setCurrentFrame(far);
    QVERIFY(viewerPainted(window));
    window.actions().goToStart->trigger();
    QCOMPARE(window.document()->currentFrame(), 0);
    QVERIFY(viewerPainted(window));
    p = rootOnScreen(window);
    QVERIFY2(inView(window, p), qPrintable(describe(0, p, window)));
    // Play from just before the far frame through it.
    window.document()->setCurrentFrame(std::max(far - 60, 0));
    window.playback()->play();
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentFrame() > std::max(far - 60, 0) + 30, 10000);
    QVERIFY(viewerPainted(window));
    p = rootOnScreen(window);
    QVERIFY2(inView(window, p), qPrintable(describe(window.document()->currentFrame(), p, window)));
    window.playback()->pause();

    // Steadier than the hips: over a second, the camera's target travels less than the root
    // does frame to frame (the sway is averaged out), and stays within reach of it.
    float rootTravel = 0.0f, targetTravel = 0.0f;
    glm::vec3 lastRoot(0.0f), lastTarget(0.0f);
    const int from = far / 2;
    for (int frame = from; frame <= from + 120; frame += 4) {
      window.document()->setCurrentFrame(frame);
      QVERIFY(viewerPainted(window));
      const glm::vec3 root =
          window.viewer()->lastDrawnScene().characters.front().pose.joints.front();
      const glm::vec3 target = window.viewer()->camera().target();
      if (frame > from) {
        rootTravel += glm::length(glm::vec2(root.x - lastRoot.x, root.z - lastRoot.z));
        targetTravel += glm::length(glm::vec2(target.x - lastTarget.x, target.z - lastTarget.z));
      }
      lastRoot = root;
      lastTarget = target;
    }
    qInfo() << "over a second: root travelled" << rootTravel << "the camera" << targetTravel;
    QVERIFY2(targetTravel < 0.8f * rootTravel,
             qPrintable(QString("camera %1, root %2").arg(targetTravel).arg(rootTravel)));

    // A pan while following moves where she stands in the view, and she stays there.
    window.document()->setCurrentFrame(0);
    QVERIFY(viewerPainted(window));
    const glm::vec3 before = rootOnScreen(window);
    QTest::mousePress(window.viewer(), Qt::MiddleButton, {}, QPoint(600, 400));
    QTest::mouseMove(window.viewer(), QPoint(700, 400));
    QTest::mouseRelease(window.viewer(), Qt::MiddleButton, {}, QPoint(700, 400));
    QVERIFY(viewerPainted(window));
    const glm::vec3 panned = rootOnScreen(window);
    QVERIFY2(panned.x > before.x + 50, qPrintable(describe(0, panned, window)));
    window.document()->setCurrentFrame(far);
    QVERIFY(viewerPainted(window));
    p = rootOnScreen(window);
    QVERIFY2(std::abs(p.x - panned.x) < 60, qPrintable(describe(far, p, window)));

    // Turned off, the camera stays where it was: she walks out of the view it framed at 0.
    window.actions().followRoot->trigger();
    QVERIFY(!window.viewer()->options().followRoot);
    window.document()->setCurrentFrame(0);
    QVERIFY(viewerPainted(window));
    window.viewer()->frameCharacters();
    QVERIFY(viewerPainted(window));
    const glm::vec3 still = rootOnScreen(window);
    window.document()->setCurrentFrame(far);
    QVERIFY(viewerPainted(window));
    p = rootOnScreen(window);
    QVERIFY2(glm::length(glm::vec2(p) - glm::vec2(still)) > 100,
             qPrintable(describe(far, p, window)));
  }

  // Turning it off is the dancer's choice, kept for the next start; a settings file written
  // by an older editor (which saved "view/followRoot" = false at every quit) does not count.
  void turningFollowOffIsRemembered() {
    {
      QSettings settings;
      settings.setValue("view/followRoot", false);  // the old key, as older editors left it
    }
    {
      MainWindow window(MainWindow::Options{});
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(window.viewer()->options().followRoot);
      window.actions().followRoot->trigger();
      QVERIFY(!window.viewer()->options().followRoot);
      window.close();
    }
    {
      MainWindow again(MainWindow::Options{});
      again.show();
      QVERIFY(QTest::qWaitForWindowExposed(&again));
      QVERIFY(!again.viewer()->options().followRoot);
      QVERIFY(!again.actions().followRoot->isChecked());
      again.actions().followRoot->trigger();  // and back on
      again.close();
    }
    MainWindow third(MainWindow::Options{});
    third.show();
    QVERIFY(QTest::qWaitForWindowExposed(&third));
    QVERIFY(third.viewer()->options().followRoot);
  }
};

CHAOREO_GUI_TEST_MAIN(CameraFollowTest)
#include "camera_follow_test.moc"
