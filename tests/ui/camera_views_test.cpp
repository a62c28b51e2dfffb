// Issue 18: camera views (front, side, top, audience), as in any animation tool. Each view's
// shortcut turns the camera to look along its axis with the whole dancer in the picture;
// with following on (the default) she stays in that view as she travels, seen from the
// same side; the audience view's eye is at a standing person's eye height.

#include <QApplication>
#include <QMenuBar>
#include <QSpinBox>
#include <QTest>
#include <glm/geometric.hpp>

#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"
#include "ui/viewer/viewer_widget.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

glm::vec3 viewDirection(const OrbitCamera& camera) {
  return glm::normalize(camera.target() - camera.eye());
}

QString vec(const glm::vec3& v) {
  return QString("(%1, %2, %3)").arg(v.x, 0, 'f', 3).arg(v.y, 0, 'f', 3).arg(v.z, 0, 'f', 3);
}

// Every joint of the drawn dancer inside the view (pixels, in front of the camera); empty
// when so, else what is out.
QString jointsOutOfView(MainWindow& window) {
  ViewerWidget* viewer = window.viewer();
  const auto& characters = viewer->lastDrawnScene().characters;
  if (characters.empty()) return "no dancer drawn";
  QString out;
  for (const glm::vec3& joint : characters.front().pose.joints) {
    const glm::vec3 p = viewer->camera().project(joint, {viewer->width(), viewer->height()});
    if (p.x < 0 || p.x > viewer->width() || p.y < 0 || p.y > viewer->height() || p.z <= 0 ||
        p.z >= 1) {
      out += QString(" joint %1 at pixel (%2, %3) depth %4;")
                 .arg(vec(joint))
                 .arg(p.x)
                 .arg(p.y)
                 .arg(p.z);
    }
  }
  return out;
}

struct Expected {
  const char* name;
  Qt::Key key;
  glm::vec3 direction;  // where the camera looks (for the audience: level part of it)
};

}  // namespace

class CameraViewsTest : public QObject {
  Q_OBJECT

 private slots:
  void eachViewLooksAlongItsAxisWithTheDancerInView() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window, /*active=*/true));
    QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
    QVERIFY(window.viewer()->options().followRoot);
    QVERIFY(viewerPainted(window));
    const int far = window.document()->frameCount() * 2 / 3;

    const Expected views[] = {{"front", Qt::Key_1, {0, 0, -1}},
                              {"side", Qt::Key_2, {-1, 0, 0}},
                              {"top", Qt::Key_3, {0, -1, 0}},
                              {"audience", Qt::Key_4, {0, 0, -1}}};
    for (const Expected& view : views) {
      // Start from a turned, zoomed-in camera somewhere along the dance.
      window.document()->setCurrentFrame(far / 3);
      window.viewer()->camera().setAngles(140.0f, 40.0f);
      window.viewer()->camera().zoom(0.3f);
      QVERIFY(viewerPainted(window));
      window.viewer()->setFocus();
      QTest::keyClick(window.viewer(), view.key, Qt::ControlModifier);  // the shortcut
      QVERIFY(viewerPainted(window));
      const OrbitCamera& camera = window.viewer()->camera();
      glm::vec3 direction = viewDirection(camera);
      qInfo() << view.name << "looks along" << vec(direction) << "eye" << vec(camera.eye());
      const QString out = jointsOutOfView(window);
      QVERIFY2(out.isEmpty(), qPrintable(QString("%1 view:%2").arg(view.name, out)));
      if (QString(view.name) == "audience") {
        // From the front, a little down onto the dancer, the eye at eye height.
        const RenderScene& scene = window.viewer()->lastDrawnScene();
        const float eyeHeight = scene.floorHeight + 0.93f * scene.bodyHeight;
        QVERIFY2(
            std::abs(camera.eye().y - eyeHeight) < 0.02f * scene.bodyHeight,
            qPrintable(QString("eye at %1, eye height %2").arg(camera.eye().y).arg(eyeHeight)));
        QVERIFY2(direction.y < 0.0f && direction.y > -0.5f, qPrintable(vec(direction)));
        direction = glm::normalize(glm::vec3(direction.x, 0.0f, direction.z));
      }
      QVERIFY2(glm::dot(direction, view.direction) > 0.999f,
               qPrintable(QString("%1 view looks along %2").arg(view.name, vec(direction))));

      // Following: far along the dance she is still in the view, seen from the same side.
      window.document()->setCurrentFrame(far);
      QVERIFY(viewerPainted(window));
      const QString outLater = jointsOutOfView(window);
      QVERIFY2(outLater.isEmpty(),
               qPrintable(QString("%1 view at frame %2:%3").arg(view.name).arg(far).arg(outLater)));
      QVERIFY(glm::length(viewDirection(window.viewer()->camera()) - viewDirection(camera)) <
              1e-4f);
    }
  }

  // Blender's numpad keys work in the view, but a digit typed into a number field is a digit.
  void numpadKeysTurnTheViewButNotWhileTyping() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window, /*active=*/true));
    QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
    QVERIFY(viewerPainted(window));
    window.viewer()->setFocus();
    QTest::keyClick(window.viewer(), Qt::Key_7, Qt::KeypadModifier);
    QVERIFY2(viewDirection(window.viewer()->camera()).y < -0.999f,
             qPrintable(vec(viewDirection(window.viewer()->camera()))));
    auto* field = window.findChild<QSpinBox*>("FrameField");
    QVERIFY(field);
    field->setFocus(Qt::MouseFocusReason);
    QTRY_VERIFY(field->hasFocus());
    field->selectAll();
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_1, Qt::KeypadModifier);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_3, Qt::KeypadModifier);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Return);
    QCOMPARE(window.document()->currentFrame(), 13);
    QVERIFY(viewDirection(window.viewer()->camera()).y < -0.999f);  // still the top view
  }

  void viewsAreInTheViewMenu() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    auto* menu = window.menuBar()->findChild<QMenu*>("CameraViewsMenu");
    QVERIFY(menu);
    QStringList texts;
    for (QAction* action : menu->actions()) {
      texts << action->text().remove('&') + " " + action->shortcut().toString();
    }
    QCOMPARE(texts, QStringList({"Front View Ctrl+1", "Side View Ctrl+2", "Top View Ctrl+3",
                                 "Audience View Ctrl+4"}));
  }
};

CHAOREO_GUI_TEST_MAIN(CameraViewsTest)
#include "camera_views_test.moc"
