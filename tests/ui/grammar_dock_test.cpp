// Issue 18, smaller items: the Grammar table on a 1366x768 laptop shows every column whole,
// speaks a dancer's words (the statistician's terms in tooltips), and counts "1 clip".

#include <QHeaderView>
#include <QLabel>
#include <QScrollBar>
#include <QTableWidget>
#include <QTest>

#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

class GrammarDockTest : public QObject {
  Q_OBJECT

 private slots:
  void tableFitsALaptopAndSpeaksPlainly() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    window.resize(1366, 768);
    QVERIFY(openAndWait(window, {salsaTake("60_01_scaled.bvh")}));
    window.workflow()->actions().trainGrammar->trigger();
    window.workflow()->waitForTask();
    QCoreApplication::processEvents();

    GrammarDock* dock = window.grammarDock();
    dock->show();
    dock->raise();
    QTest::qWait(50);  // let the layout settle at the new window size
    QTableWidget* table = dock->table();
    QVERIFY(table->rowCount() > 10);

    const QString summary = dock->summary()->text();
    QVERIFY2(summary.startsWith("1 clip, "), qPrintable(summary));  // not "1 clips"
    QVERIFY2(!summary.contains("p95"), qPrintable(summary));

    // Every column ends inside the table's visible area: nothing to scroll to, nothing cut.
    QHeaderView* header = table->horizontalHeader();
    const int last = table->columnCount() - 1;
    const int rightEdge = header->sectionViewportPosition(last) + header->sectionSize(last);
    qInfo() << "grammar table: columns end at" << rightEdge << "of" << table->viewport()->width()
            << "px; dock" << dock->width() << "px wide";
    QVERIFY2(rightEdge <= table->viewport()->width(),
             qPrintable(QString("%1 > %2").arg(rightEdge).arg(table->viewport()->width())));
    QCOMPARE(table->horizontalScrollBar()->maximum(), 0);
    if (!qEnvironmentVariableIsEmpty("CHAOREO_TEST_GRAB"))
      dock->grab().save(qEnvironmentVariable("CHAOREO_TEST_GRAB"));

    // Plain headers; the technical meaning is one hover away.
    for (int column = 0; column <= last; ++column) {
      const QTableWidgetItem* item = table->horizontalHeaderItem(column);
      QVERIFY(item);
      QVERIFY2(!item->text().contains("p95") && !item->text().contains("States") &&
                   !item->text().contains("Edges"),
               qPrintable(item->text()));
      QVERIFY2(!item->toolTip().isEmpty(), qPrintable(item->text()));
    }
  }
};

CHAOREO_GUI_TEST_MAIN(GrammarDockTest)
#include "grammar_dock_test.moc"
