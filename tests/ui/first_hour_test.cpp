// Issue 18's first-hour problems, each reproduced as a new user meets it in the main window:
// typing decimals in the Variation panel, the wheel over unfocused spin boxes, projects opened
// like any file, generating again over accepted fills, and the window at 1366x768.

#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLayout>
#include <QLineEdit>
#include <QMainWindow>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>

#include "tests/support/corpus.h"
#include "tests/ui/support/fill_fixture.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/app/dark_theme.h"
#include "ui/commands/accept_fill_command.h"
#include "ui/document/project_session.h"
#include "ui/inspector/inspector_dock.h"
#include "ui/main_window.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/viewer/viewer_widget.h"
#include "ui/workflow/variation_inspector_dock.h"
#include "ui/workflow/variation_track_dock.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

// What a user does: click into the box, select its text, type, press Enter.
void typeInto(QDoubleSpinBox* box, const QString& text) {
  box->setFocus();
  QLineEdit* edit = box->findChild<QLineEdit*>();
  edit->selectAll();
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
}

// One notch of the wheel up over the middle of `widget`, as the window system delivers it.
void wheelUp(QWidget* widget) {
  const QPointF at(widget->width() / 2.0, widget->height() / 2.0);
  QWheelEvent event(at, widget->mapToGlobal(at), QPoint(0, 0), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(widget, &event);
}

QString salsaClip() {
  return testing::salsaTake("60_01_scaled.bvh");
}

// Answers the next message box with `answer`, noting the buttons it offered.
void answerNextMessageBox(QMessageBox::StandardButton answer,
                          QMessageBox::StandardButtons* offered) {
  QTimer::singleShot(0, [answer, offered] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return answerNextMessageBox(answer, offered);  // not shown yet
    *offered = box->standardButtons();
    if (QAbstractButton* button = box->button(answer)) return button->click();
    box->reject();  // not offered: close it as Escape would
  });
}

// Clicks the button labelled `text` in the next message box.
void clickInNextMessageBox(const QString& text) {
  QTimer::singleShot(0, [text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return clickInNextMessageBox(text);
    for (QAbstractButton* button : box->buttons()) {
      if (button->text().remove('&') == text) return button->click();
    }
    box->reject();
  });
}

// A fill over frames [begin, begin + 3) of variation 0 holding the source's first posture.
ProjectFill fillAt(const Clip& source, int begin) {
  return testing::postureFill(source, begin);
}

// Each dock's name and minimum size: where the height goes when the window does not fit.
QString dockMinimums(QMainWindow& window) {
  QString docks;
  for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
    const QSize m = dock->minimumSizeHint();
    docks += QString(" %1 %2x%3 (at %4x%5)")
                 .arg(dock->objectName())
                 .arg(m.width())
                 .arg(m.height())
                 .arg(dock->width())
                 .arg(dock->height());
  }
  return docks;
}

// The toolbar buttons a user cannot reach: cut by the window's edge or hidden with no overflow
// menu to find them in (`overflowAllowed`: a button in the overflow menu is reachable).
QStringList toolbarProblems(QMainWindow& window, bool overflowAllowed) {
  QStringList problems;
  for (QToolBar* bar : window.findChildren<QToolBar*>()) {
    if (!bar->isVisible()) continue;
    if (!window.rect().contains(bar->geometry())) problems << bar->objectName() + " is cut";
    auto* overflow = bar->findChild<QToolButton*>("qt_toolbar_ext_button");
    const bool overflowShown = overflow && overflow->isVisible();
    for (QAction* action : bar->actions()) {
      if (action->isSeparator() || !action->isVisible()) continue;
      QWidget* button = bar->widgetForAction(action);
      const bool shown = button && button->isVisible() &&
                         bar->rect().contains(button->geometry()) &&
                         (!overflowShown || !button->geometry().intersects(overflow->geometry()));
      const bool inOverflow = overflowAllowed && overflowShown && button && !button->isVisible();
      if (!shown && !inOverflow) problems << action->text().remove('&') + " is cut off";
    }
  }
  return problems;
}

}  // namespace

class FirstHourTest : public QObject {
  Q_OBJECT

 private slots:
  // The editor's own look: its style sheet sets the toolbar's and the docks' sizes.
  void initTestCase() { applyDarkTheme(*qApp); }

  // Item 1: "0.2" in Perturbation and "0.25" in Jarring threshold are kept as typed, and
  // each typed value is one undo step, not one per keystroke.
  void variationPanelTakesTypedDecimals() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    Document* document = window.document();
    QUndoStack* stack = document->undoStack();
    VariationInspectorDock* panel = window.variationInspector();
    const VariationParameters start = document->variationParameters();
    const int steps = stack->count();

    QDoubleSpinBox* x = panel->perturbationBox(0);
    typeInto(x, "0.2");
    QCOMPARE(x->value(), 0.2);
    QCOMPARE(document->variationParameters().perturbation.x(), 0.2);
    QCOMPARE(stack->count(), steps + 1);
    typeInto(x, "0.3");  // a second value typed is a second step
    QCOMPARE(document->variationParameters().perturbation.x(), 0.3);
    QCOMPARE(stack->count(), steps + 2);
    stack->undo();
    QCOMPARE(x->value(), 0.2);

    QDoubleSpinBox* threshold = panel->jarringThresholdBox();
    typeInto(threshold, "0.25");
    QCOMPARE(threshold->value(), 0.25);
    QCOMPARE(document->variationParameters().jarringThreshold, 0.25);
    typeInto(threshold, ".25");  // the same value again: no step
    QCOMPARE(stack->count(), steps + 2);

    stack->undo();
    QCOMPARE(document->variationParameters().jarringThreshold, start.jarringThreshold);
    stack->undo();
    QVERIFY(document->variationParameters() == start);
    QCOMPARE(x->value(), start.perturbation.x());
  }

  // Item 7: scrolling over the Inspector leaves its boxes alone; a box the user clicked into
  // still takes the wheel.
  void wheelChangesOnlyFocusedSpinBoxes() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    const QList<QSpinBox*> boxes = window.inspector()->findChildren<QSpinBox*>();
    QVERIFY(!boxes.isEmpty());
    QSpinBox* ghosts = boxes.front();
    for (QCheckBox* box : window.inspector()->findChildren<QCheckBox*>()) {
      if (box->text() == "Onion skins") box->setChecked(true);  // the Ghosts box is live
    }
    QVERIFY(ghosts->isEnabled());
    ghosts->setValue(ghosts->minimum() + 1);  // room to move either way
    window.viewer()->setFocus();
    QTRY_VERIFY(!ghosts->hasFocus());
    const int before = ghosts->value();
    wheelUp(ghosts);
    QCOMPARE(ghosts->value(), before);
    QVERIFY(!ghosts->hasFocus());  // the wheel does not take the focus either
    ghosts->setFocus();
    QTRY_VERIFY(ghosts->hasFocus());
    wheelUp(ghosts);
    QCOMPARE(ghosts->value(), before + ghosts->singleStep());
  }

  // Item 3: Generate again over a variation with accepted fills asks first; the fills survive
  // Cancel, "Keep as New Variation" (the old one is still there to pick) and Replace's undo.
  void generateAgainKeepsAcceptedFills() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(openAndWait(window, {salsaClip()}));
    Document* document = window.document();
    QVERIFY(window.workflow()->generateVariation());  // no fills yet: no question
    window.workflow()->waitForTask();                 // generating runs off the GUI thread
    QCOMPARE(document->variationCount(), 1);
    document->undoStack()->push(
        new AcceptFillCommand(document, 0, fillAt(*document->clip(0).clip, 30)));
    QCOMPARE(document->variation(0).variation.fills.size(), std::size_t{1});
    const std::string firstName = document->variation(0).variation.name;

    clickInNextMessageBox("Cancel");
    QVERIFY(!window.workflow()->generateVariation());
    QCOMPARE(document->variationCount(), 1);
    QCOMPARE(document->variation(0).variation.fills.size(), std::size_t{1});

    clickInNextMessageBox("Keep as New Variation");
    QVERIFY(window.workflow()->generateVariation());
    window.workflow()->waitForTask();
    QCOMPARE(document->variationCount(), 2);
    QCOMPARE(document->activeVariation(), 1);
    QCOMPARE(document->variation(0).variation.fills.size(), std::size_t{1});
    // The kept one can be shown again from the Variation panel.
    QComboBox* shown = window.variationInspector()->shownVariationBox();
    QCOMPARE(shown->count(), 2);
    QVERIFY(shown->isEnabled());
    shown->setCurrentIndex(0);
    emit shown->activated(0);  // what a user's pick emits
    QCOMPARE(document->activeVariation(), 0);

    clickInNextMessageBox("Replace");
    QVERIFY(window.workflow()->generateVariation());
    window.workflow()->waitForTask();
    QCOMPARE(document->variationCount(), 2);
    QCOMPARE(document->activeVariation(), 0);
    QCOMPARE(document->variation(0).variation.name, firstName);
    QCOMPARE(document->variation(0).variation.fills.size(), std::size_t{0});
    document->undoStack()->undo();
    QCOMPARE(document->variationCount(), 2);
    QCOMPARE(document->variation(0).variation.fills.size(), std::size_t{1});
  }

  // Item 2: the window fits a 1366x768 laptop screen. Empty, its minimum leaves room for a
  // title bar and a panel; with a clip and a variation shown it takes 1366x768 exactly, every
  // toolbar action is on screen or in its toolbar's overflow menu, no dock reaches past the
  // window, and the timeline and the variation track show their content whole (the side
  // panels may scroll).
  void windowFitsSmallLaptop() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.resize(1366, 768);  // before show, as a restored geometry or --screenshot --size
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.size(), QSize(1366, 768));
    const QSize minimum = window.minimumSizeHint().expandedTo(window.minimumSize());
    QVERIFY2(minimum.width() <= 1366 && minimum.height() <= 768 - 80,
             qPrintable(QString("minimum %1x%2;%3")
                            .arg(minimum.width())
                            .arg(minimum.height())
                            .arg(dockMinimums(window))));

    QVERIFY(openAndWait(window, {salsaClip()}));
    QVERIFY(window.workflow()->generateVariation());
    window.workflow()->waitForTask();
    QVERIFY(window.document()->variationCount() == 1);
    QTest::qWait(100);  // docks that fit their content do so from the event loop
    QCOMPARE(window.size(), QSize(1366, 768));
    qInfo().noquote() << "docks at 1366x768:" << dockMinimums(window);

    // At 1366 every toolbar button is on screen; narrower, the ones that do not fit are in
    // the toolbar's overflow menu.
    QCOMPARE(toolbarProblems(window, false), QStringList{});
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
      if (!dock->isVisible() || dock->isFloating() || dock->visibleRegion().isEmpty()) continue;
      QVERIFY2(window.rect().contains(dock->geometry()), qPrintable(dock->objectName()));
      auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
      const QSize room = scroll ? scroll->viewport()->size() : dock->widget()->size();
      const QSize needed = (scroll ? scroll->widget() : dock->widget())->minimumSizeHint();
      QVERIFY2(room.width() >= needed.width(),
               qPrintable(dock->objectName() + " is cut at its right"));
      if (dock == window.timeline() || dock == window.variationTrackDock()) {
        QVERIFY2(room.height() >= needed.height(),
                 qPrintable(QString("%1 is cut: content %2 high in %3")
                                .arg(dock->objectName())
                                .arg(needed.height())
                                .arg(room.height())));
      }
    }
    window.resize(1100, 768);
    QTRY_COMPARE(window.size(), QSize(1100, 768));
    QCOMPARE(toolbarProblems(window, true), QStringList{});
  }

  // Item 8: a project given as a file (command line, Open, drop, Open Recent) opens as a
  // project, and is listed under Open Recent.
  void projectOpensLikeAnyFile() {
    QTemporaryDir folder;
    const QString path = folder.filePath("dance.chaoreo");
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      QVERIFY(openAndWait(window, {salsaClip()}));
      QVERIFY(window.project()->save(path));
    }
    MainWindow window(MainWindow::Options{.useSettings = false});
    QStringList failures;
    connect(&window, &MainWindow::filesFailed, this,
            [&failures](const QString& message) { failures << message; });
    QVERIFY(openAndWait(window, {path}));
    QCOMPARE(failures, QStringList{});
    QCOMPARE(window.document()->fileName(), QFileInfo(path).absoluteFilePath());
    QCOMPARE(window.document()->clipCount(), 1);
    QVERIFY(!window.document()->isModified());
    QVERIFY(!window.recentFiles().isEmpty());
    QCOMPARE(window.recentFiles().front(), QFileInfo(path).absoluteFilePath());
  }

  // Item 8: New Project with unsaved edits offers Save, Discard and Cancel; Cancel keeps them.
  void newProjectOffersSave() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    window.variationInspector()->perturbationBox(0)->setValue(0.7);  // an edit
    QVERIFY(window.document()->isModified());
    QMessageBox::StandardButtons offered;
    answerNextMessageBox(QMessageBox::Cancel, &offered);
    window.actions().newProject->trigger();
    QCOMPARE(offered, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    QVERIFY(window.document()->isModified());
    QCOMPARE(window.document()->variationParameters().perturbation.x(), 0.7);
    answerNextMessageBox(QMessageBox::Discard, &offered);
    window.actions().newProject->trigger();
    QVERIFY(!window.document()->isModified());
  }
};

CHAOREO_GUI_TEST_MAIN(FirstHourTest)
#include "first_hour_test.moc"
