// Issue 18, smaller items of the timeline: the last frame label is not cut at the right
// edge; the 8-count labels never overlap (at 180 bpm "1·12" ran into the next count); after
// typing a frame into the Frame field and pressing Enter, Left/Right step frames again.

#include <QApplication>
#include <QSpinBox>
#include <QTest>

#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"
#include "ui/timeline/ruler_labels.h"
#include "ui/timeline/timeline_ruler.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

QString describe(const RulerLabel& label) {
  return QString("'%1' at [%2, %3]").arg(label.text).arg(label.box.left()).arg(label.box.right());
}

// Labels in one row (same top) must not touch; every label inside the widget's width.
QString overlapsOrCut(const std::vector<RulerLabel>& labels, int width) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const RulerLabel& a = labels[i];
    if (a.box.left() < 0 || a.box.right() > width) {
      return QString("%1 cut in a %2 px ruler").arg(describe(a)).arg(width);
    }
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      const RulerLabel& b = labels[j];
      if (a.box.top() == b.box.top() && a.box.intersects(b.box)) {
        return QString("%1 overlaps %2").arg(describe(a), describe(b));
      }
    }
  }
  return {};
}

}  // namespace

class TimelineLabelsTest : public QObject {
  Q_OBJECT

 private slots:
  void frameLabelsAreNeverCutAtTheRightEdge() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
    QCOMPARE(window.document()->frameCount(), 2242);  // major ticks up to 2200, near the end
    TimelineRuler ruler(window.document());
    int lastShownAtTheEdge = 0;
    for (int width = 500; width <= 2000; width += 7) {
      ruler.resize(width, ruler.minimumSizeHint().height());
      const std::vector<RulerLabel> labels = ruler.frameLabels();
      const QString problem = overlapsOrCut(labels, width);
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
      if (std::any_of(labels.begin(), labels.end(),
                      [](const RulerLabel& l) { return l.text == "2200"; })) {
        ++lastShownAtTheEdge;
      }
    }
    // The last number is moved beside its tick, not dropped, wherever there is room for it.
    qInfo() << "'2200' shown at" << lastShownAtTheEdge << "of 215 widths";
    QVERIFY(lastShownAtTheEdge > 100);
  }

  void countLabelsNeverOverlapAt180Bpm() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
    TimelineRuler ruler(window.document());
    ruler.setShowCounts(true);
    for (const double bpm : {90.0, 120.0, 180.0, 240.0}) {
      ruler.setTempo(bpm);
      for (int width = 500; width <= 2000; width += 50) {
        ruler.resize(width, ruler.minimumSizeHint().height());
        const std::vector<RulerLabel> labels = ruler.countLabels();
        const QString problem = overlapsOrCut(labels, width);
        QVERIFY2(problem.isEmpty(), qPrintable(QString("%1 bpm: %2").arg(bpm).arg(problem)));
        // The eights stay readable: the first "1" and most of the others keep their label.
        QVERIFY(!labels.empty());
        QCOMPARE(labels.front().text, QString("1·1"));
        const auto downbeats = std::count_if(labels.begin(), labels.end(),
                                             [](const RulerLabel& l) { return l.downbeat; });
        const double eights = 18.68 / (8 * 60.0 / bpm);  // the take lasts 18.68 s
        QVERIFY2(downbeats >= 0.4 * eights - 1,
                 qPrintable(QString("%1 of %2 eights labelled").arg(downbeats).arg(eights)));
      }
    }
    // A picture to look at: CHAOREO_SHOT_DIR=DIR saves the ruler at 180 bpm, 1000 px wide.
    if (const QString dir = qEnvironmentVariable("CHAOREO_SHOT_DIR"); !dir.isEmpty()) {
      ruler.setTempo(180);
      ruler.resize(1000, ruler.minimumSizeHint().height());
      QVERIFY(ruler.grab().save(dir + "/ruler-180bpm.png"));
    }
    // Wide enough, at 180 bpm every count has its label.
    ruler.setTempo(180);
    ruler.resize(6000, ruler.minimumSizeHint().height());
    QCOMPARE(static_cast<int>(ruler.countLabels().size()), 57);  // 18.68 s at 3 beats/s
  }

  void leftRightStepFramesAfterTypingInTheFrameField() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window, /*active=*/true));
    QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
    auto* field = window.findChild<QSpinBox*>("FrameField");
    QVERIFY(field);
    field->setFocus(Qt::MouseFocusReason);
    QTRY_VERIFY(field->hasFocus());
    field->selectAll();
    QTest::keyClicks(QApplication::focusWidget(), "100");
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Return);
    QCOMPARE(window.document()->currentFrame(), 100);
    QVERIFY(QApplication::focusWidget());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Right);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Right);
    QCOMPARE(window.document()->currentFrame(), 102);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Left);
    QCOMPARE(window.document()->currentFrame(), 101);
    QCOMPARE(field->value(), 101);
  }
};

CHAOREO_GUI_TEST_MAIN(TimelineLabelsTest)
#include "timeline_labels_test.moc"
