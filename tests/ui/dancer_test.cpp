// Issue 18: dancers with a name and a colour, kept in the project. The Inspector's Dancer row
// names the shown take's dancer and colours her body (one undo step each); the viewer draws
// her in it, beside or with her partner; the project keeps both; a variation has no dancer
// of its own (it is drawn in the colour of its place).

#include <QImage>
#include <QLineEdit>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/document/project_session.h"
#include "ui/inspector/dancer_row.h"
#include "ui/inspector/inspector_dock.h"
#include "ui/main_window.h"
#include "ui/viewer/scene_builder.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

void typeName(QLineEdit* field, const QString& name) {
  field->setFocus();
  field->selectAll();
  QTest::keyClicks(field, name);
  QTest::keyClick(field, Qt::Key_Return);
}

glm::vec3 rgb(const char* hex) {
  const QColor c(hex);
  return glm::vec3(c.redF(), c.greenF(), c.blueF());
}

bool near(const glm::vec3& a, const glm::vec3& b) {
  return glm::length(a - b) < 1e-3f;
}

// Pixels of a saturated colour within 15 degrees of `hue` (shading changes the value, not the
// hue, so a body drawn in a colour is found whatever its lighting).
int pixelsOfHue(const QImage& image, double hue) {
  int count = 0;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) {
      const QColor c = image.pixelColor(x, y).toHsv();
      if (c.hsvSaturationF() < 0.45 || c.valueF() < 0.25 || c.hsvHue() < 0) continue;
      const double d = std::abs(c.hsvHue() - hue);
      if (std::min(d, 360.0 - d) <= 15.0) ++count;
    }
  }
  return count;
}

}  // namespace

class DancerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void dancersKeepTheirNameAndColour() {
    QTemporaryDir folder;
    const QString project = folder.filePath("couple.chaoreo");
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      window.show();
      QVERIFY(openAndWait(window, {salsaTake("60_01_scaled.bvh"), salsaTake("61_01_scaled.bvh")}));
      Document* document = window.document();
      document->setActiveClip(0);
      DancerRow* row = window.inspector()->dancerRow();
      QVERIFY(row->isEnabled());
      QCOMPARE(row->nameField()->placeholderText(), QString("60_01_scaled"));

      // Name and colour the leader (one undo step each), then the follower.
      const int steps = document->undoStack()->count();
      typeName(row->nameField(), "Carlos");
      QCOMPARE(document->dancer(0).name, std::string("Carlos"));
      QCOMPARE(document->undoStack()->count(), steps + 1);
      QVERIFY(viewerPainted(window));
      const int cyanBefore = pixelsOfHue(window.viewer()->grabFramebuffer(), 180.0);
      const int paints = window.viewer()->paintCount();
      row->chooseColor(QColor("#20c0c0"));
      QCOMPARE(document->dancer(0).color, std::string("#20c0c0"));
      // The viewer redraws by itself, and his body is drawn in his colour (a body is ~2500
      // sampled pixels at this size; some grid and trail pixels were near cyan before).
      QVERIFY(QTest::qWaitFor([&] { return window.viewer()->paintCount() > paints; }, 5000));
      const int cyanAfter = pixelsOfHue(window.viewer()->grabFramebuffer(), 180.0);
      QVERIFY2(
          cyanAfter - cyanBefore > 1000,
          qPrintable(QString("cyan pixels %1 before, %2 after").arg(cyanBefore).arg(cyanAfter)));
      QCOMPARE(document->undoStack()->count(), steps + 2);
      typeName(row->nameField(), "Carlos");  // the same name again: no edit
      QCOMPARE(document->undoStack()->count(), steps + 2);
      document->setActiveClip(1);
      QCOMPARE(row->nameField()->text(), QString());  // her own row, not his
      typeName(row->nameField(), "Maria");
      row->chooseColor(QColor("#e0407a"));
      QCOMPARE(document->dancerName(1), QString("Maria"));

      // Dancing together in one space: each in her colour, the partner a see-through shell.
      document->setActiveClip(0);
      document->setCompareClip(1);
      ViewOptions options = window.viewer()->options();
      options.sideBySide = false;
      window.viewer()->setOptions(options);
      RenderScene scene = buildScene(*document, window.viewer()->options());
      QCOMPARE(scene.characters.size(), std::size_t(2));
      QVERIFY(near(scene.characters[0].color, rgb("#20c0c0")));
      QVERIFY(near(scene.characters[1].color, rgb("#e0407a")));
      QVERIFY(!scene.characters[0].seeThrough);
      QVERIFY(scene.characters[1].seeThrough);
      QCOMPARE(dancerColor(*document, 1, 1), QColor("#e0407a"));

      // Undo takes Maria's colour back to her place's; redo gives it again.
      document->undoStack()->undo();
      scene = buildScene(*document, window.viewer()->options());
      QVERIFY(near(scene.characters[1].color, characterColor(1)));
      document->undoStack()->redo();
      QCOMPARE(document->dancer(1).color, std::string("#e0407a"));

      // The reset button gives Carlos his place's colour back.
      QToolButton* reset = row->findChild<QToolButton*>("DancerDefaultColorButton");
      QVERIFY(reset && reset->isEnabled());
      reset->click();
      QCOMPARE(document->dancer(0).color, std::string());
      document->undoStack()->undo();
      QCOMPARE(document->dancer(0).color, std::string("#20c0c0"));

      // A variation has no dancer of its own.
      QVERIFY(window.workflow()->generateVariation());
      window.workflow()->waitForTask();
      QVERIFY(document->isDerived(document->activeClipIndex()));
      QVERIFY(!row->isEnabled());
      QVERIFY(window.project()->save(project));
    }
    // Reopened: both dancers as they were named and coloured.
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(openAndWait(window, {project}));
    Document* document = window.document();
    QCOMPARE(document->dancer(0), (ProjectDancer{"Carlos", "#20c0c0"}));
    QCOMPARE(document->dancer(1), (ProjectDancer{"Maria", "#e0407a"}));
    document->setActiveClip(1);
    QCOMPARE(window.inspector()->dancerRow()->nameField()->text(), QString("Maria"));
    const RenderScene scene = buildScene(*document, window.viewer()->options());
    QVERIFY(near(scene.characters[0].color, rgb("#e0407a")));
  }
};

CHAOREO_GUI_TEST_MAIN(DancerTest)
#include "dancer_test.moc"
