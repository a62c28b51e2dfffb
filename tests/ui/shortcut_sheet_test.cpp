// Issue 18: Help has a shortcut sheet. F1 opens it; it lists every menu command that has a key,
// with that key, and the 3D view's gestures; typing filters it; no key belongs to two commands.

#include "ui/help/shortcut_sheet.h"

#include <QAction>
#include <QLineEdit>
#include <QMap>
#include <QMenuBar>
#include <QTest>
#include <QTreeWidget>

#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

// The rows the sheet shows (group, command, keys), hidden ones left out.
QStringList shownRows(const QTreeWidget& tree) {
  QStringList rows;
  for (int g = 0; g < tree.topLevelItemCount(); ++g) {
    const QTreeWidgetItem* group = tree.topLevelItem(g);
    if (group->isHidden()) continue;
    for (int i = 0; i < group->childCount(); ++i) {
      const QTreeWidgetItem* item = group->child(i);
      if (!item->isHidden()) rows << group->text(0) + " | " + item->text(0) + " | " + item->text(1);
    }
  }
  return rows;
}

}  // namespace

class ShortcutSheetTest : public QObject {
  Q_OBJECT

 private slots:
  void f1ShowsEveryKeyAndTypingFilters() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window, /*active=*/true));
    QTest::keyClick(&window, Qt::Key_F1);
    ShortcutSheet* sheet = nullptr;
    QVERIFY(QTest::qWaitFor([&] { return (sheet = window.findChild<ShortcutSheet*>()); }, 2000));
    QVERIFY(QTest::qWaitForWindowExposed(sheet));
    const QStringList rows = shownRows(*sheet->tree());
    qInfo() << rows.size() << "rows, e.g." << rows.mid(0, 3);
    // One group per menu, in menu order (a submenu does not split its menu in two).
    QStringList groups;
    for (int g = 0; g < sheet->tree()->topLevelItemCount(); ++g)
      groups << sheet->tree()->topLevelItem(g)->text(0);
    QCOMPARE(groups.join(","), QString("File,Edit,View,Grammar,Variation,Playback,Help,3D view"));

    // Known commands with their keys, as the menus give them.
    QVERIFY2(rows.contains("Playback | Play | Space"), qPrintable(rows.join('\n')));
    QVERIFY2(rows.contains("File | Save Project | Ctrl+S"), qPrintable(rows.join('\n')));
    const QString front =
        window.actions().viewFront->shortcuts().last().toString(QKeySequence::NativeText);
    QVERIFY2(rows.contains("View | Camera › Front View | Ctrl+1, " + front),
             qPrintable(rows.join('\n')));
    QVERIFY2(rows.contains("3D view | Turn the camera around the dancer | Left drag"),
             qPrintable(rows.join('\n')));

    // Every command of the menus that has a key is on the sheet, once.
    int withKeys = 0;
    std::function<void(const QMenu*)> walk = [&](const QMenu* menu) {
      for (QAction* action : menu->actions()) {
        if (action->menu()) {
          walk(action->menu());
        } else if (!action->shortcut().isEmpty()) {
          ++withKeys;
          const QString keys = action->shortcut().toString(QKeySequence::NativeText);
          QCOMPARE(rows.filter(" | " + keys).isEmpty(), false);
        }
      }
    };
    for (QAction* top : window.menuBar()->actions()) walk(top->menu());
    QCOMPARE(static_cast<int>(menuShortcuts(*window.menuBar()).size()), withKeys);
    QVERIFY(withKeys >= 30);

    // No key is bound to two commands: Qt would call it ambiguous and run neither.
    QMap<QString, QString> owner;
    for (QAction* action : window.findChildren<QAction*>()) {
      for (const QKeySequence& key : action->shortcuts()) {
        const QString name = key.toString(QKeySequence::PortableText);
        QVERIFY2(!owner.contains(name) || owner[name] == action->text(),
                 qPrintable(name + ": " + owner.value(name) + " and " + action->text()));
        owner[name] = action->text();
      }
    }

    // Typing filters by command or key.
    QTest::keyClicks(sheet->filter(), "camera");
    const QStringList camera = shownRows(*sheet->tree());
    QVERIFY(!camera.isEmpty() && camera.size() < rows.size());
    for (const QString& row : camera)
      QVERIFY2(row.contains("camera", Qt::CaseInsensitive), qPrintable(row));
    sheet->filter()->clear();
    QCOMPARE(shownRows(*sheet->tree()).size(), rows.size());

    // F1 again brings the same sheet forward rather than a second one.
    window.actions().shortcutSheet->trigger();
    QCOMPARE(window.findChildren<ShortcutSheet*>().size(), 1);
    if (!qEnvironmentVariableIsEmpty("CHAOREO_TEST_GRAB"))
      sheet->grab().save(qEnvironmentVariable("CHAOREO_TEST_GRAB"));
  }
};

CHAOREO_GUI_TEST_MAIN(ShortcutSheetTest)
#include "shortcut_sheet_test.moc"
