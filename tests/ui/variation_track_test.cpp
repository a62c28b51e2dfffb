// Issue 18 item 5: the Variation Track under the timeline, as a dancer reads it. Each tick
// sits under its frame on the ruler above (at several window widths), tells its frames and
// score in a tooltip, and a legend beside the track says what the colours mean.

#include "ui/workflow/variation_track.h"

#include <QHelpEvent>
#include <QLabel>
#include <QRegularExpression>
#include <QTest>
#include <QToolTip>
#include <QUndoStack>

#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/commands/accept_fill_command.h"
#include "ui/main_window.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/timeline/timeline_ruler.h"
#include "ui/workflow/variation_track_dock.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

// A salsa take with a variation generated from it, shown (the variation's clip is active).
void openSalsaVariation(MainWindow& window) {
  QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
  QVERIFY(window.workflow()->generateVariation());
  window.workflow()->waitForTask();
  QCOMPARE(window.document()->variationCount(), 1);
  QCOMPARE(window.document()->activeClipIndex(), window.document()->shownVariationClip());
  QVERIFY(window.document()->variation(0).variation.transitions.size() >= 3);
  QCoreApplication::processEvents();
}

// Transitions to check: the first, one near frame 812 (where the issue saw 70 px), the last.
std::vector<int> probes(const ProjectVariation& v) {
  const auto& t = v.transitions;
  const auto near812 = std::min_element(t.begin(), t.end(), [](const auto& a, const auto& b) {
    return std::abs(a.index - 812) < std::abs(b.index - 812);
  });
  return {t.front().index, near812->index, t.back().index};
}

// The tooltip a pointer resting at `at` over `widget` brings up.
QString hoverText(QWidget* widget, const QPoint& at) {
  QToolTip::hideText();
  QHelpEvent hover(QEvent::ToolTip, at, widget->mapToGlobal(at));
  QCoreApplication::sendEvent(widget, &hover);
  if (!QTest::qWaitFor([] { return QToolTip::isVisible(); }, 2000)) return {};
  return QToolTip::text();
}

double windowX(const QWidget* widget, double x, const QWidget* window) {
  return widget->mapTo(window, QPointF(x, 0.0)).x();
}

}  // namespace

class VariationTrackTest : public QObject {
  Q_OBJECT

 private slots:
  // A transition's tick and its frame on the ruler have one x, whatever the window's width.
  void tickSitsUnderItsFrameOnTheRuler() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    openSalsaVariation(window);
    const ProjectVariation& v = window.document()->variation(0).variation;
    QCOMPARE(window.document()->frameCount(), static_cast<int>(v.order.size()));
    TimelineRuler* ruler = window.timeline()->ruler();
    VariationTrack* track = window.variationTrackDock()->track();
    for (const int width : {1400, 1100, 1800}) {
      window.resize(width, 900);
      QTRY_COMPARE(window.width(), width);
      QCoreApplication::processEvents();
      for (const int frame : probes(v)) {
        const double onRuler = windowX(ruler, ruler->xForFrame(frame), &window);
        const double onTrack = windowX(track, track->xOfFrame(frame), &window);
        QVERIFY2(std::abs(onRuler - onTrack) <= 1.5,
                 qPrintable(QString("width %1, frame %2: ruler x %3, tick x %4")
                                .arg(width)
                                .arg(frame)
                                .arg(onRuler)
                                .arg(onTrack)));
        // And a click on the tick lands on that transition.
        QCOMPARE(track->transitionNear(track->xOfFrame(frame)), frame);
      }
    }
    // With the timeline closed the track keeps its own margins: every frame inside it.
    window.timeline()->hide();
    QCoreApplication::processEvents();
    const int last = static_cast<int>(v.order.size()) - 1;
    QVERIFY(track->xOfFrame(0) >= 0.0);
    QVERIFY(track->xOfFrame(last) <= track->width());
    QVERIFY(track->xOfFrame(last) - track->xOfFrame(0) > track->width() * 0.9);
  }

  // Hovering a tick shows its frames and score, and whether it is smoothed yet.
  void tickToolTipGivesFramesAndScore() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    openSalsaVariation(window);
    Document* document = window.document();
    const ProjectVariation& v = document->variation(0).variation;
    // Far from its neighbours, so the pointer is over this tick alone.
    const ProjectTransition* probe = nullptr;
    for (std::size_t i = 1; i + 1 < v.transitions.size() && !probe; ++i) {
      if (v.transitions[i].index - v.transitions[i - 1].index > 40 &&
          v.transitions[i + 1].index - v.transitions[i].index > 40)
        probe = &v.transitions[i];
    }
    QVERIFY(probe);
    const ProjectTransition t = *probe;
    VariationTrack* track = window.variationTrackDock()->track();
    const QPoint at(qRound(track->xOfFrame(t.index)), track->height() / 2);
    const QString tip = hoverText(track, at);
    const double threshold = v.parameters.jarringThreshold;
    QVERIFY2(tip.contains(QString("Transition %1→%2").arg(t.index - 1).arg(t.index)),
             qPrintable(tip));
    QVERIFY2(tip.contains(QString("jump %1").arg(t.score, 0, 'f', 2)), qPrintable(tip));
    QVERIFY2(
        tip.contains((t.jarring ? "jarring ≥ " : "mild < ") + QString::number(threshold, 'f', 2)),
        qPrintable(tip));
    QVERIFY2(tip.contains(QString("source frame %1, then %2").arg(t.from).arg(t.to)),
             qPrintable(tip));
    QVERIFY2(tip.contains("unsmoothed"), qPrintable(tip));

    // Accept a fill over it: the tooltip says so.
    const Clip& source = *document->clip(v.sourceClip).clip;
    const Posture posture = source.motion.posture(source.skeleton, 0);
    ProjectFill fill;
    fill.transitionIndex = t.index;
    fill.begin = t.index - 1;
    fill.end = t.index + 2;
    for (int i = 0; i < 3; ++i) {
      fill.rotations.push_back(posture.rotations);
      fill.translations.push_back(posture.translations);
    }
    document->undoStack()->push(new AcceptFillCommand(document, 0, fill));
    QVERIFY2(hoverText(track, at).contains("· smoothed"), qPrintable(hoverText(track, at)));
    // Between ticks: the frame under the pointer and what a click does.
    const int between = t.index + 20;
    const QString help =
        hoverText(track, QPoint(qRound(track->xOfFrame(between)), track->height() / 2));
    QVERIFY2(!help.contains("Transition"), qPrintable(help));
    // (a pixel is more than a frame here: within two frames)
    const QRegularExpressionMatch frame = QRegularExpression("Frame (\\d+)").match(help);
    QVERIFY2(frame.hasMatch() && std::abs(frame.captured(1).toInt() - between) <= 2,
             qPrintable(help));
  }

  // The legend beside the track names every colour the ticks and segments are drawn in.
  void legendNamesTheColours() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    openSalsaVariation(window);
    const double threshold = window.document()->variation(0).variation.parameters.jarringThreshold;
    auto* legend = window.variationTrackDock()->findChild<QLabel*>("VariationTrackLegend");
    QVERIFY(legend);
    QVERIFY(legend->isVisible());
    QVERIFY(legend->width() > 200);
    const QString text = legend->text();
    const std::pair<QColor, QString> entries[] = {
        {VariationTrack::scoreColour(0.0, threshold), "mild"},
        {VariationTrack::scoreColour(threshold, threshold),
         "jarring ≥ " + QString::number(threshold, 'f', 2)},
        {VariationTrack::scoreColour(3 * threshold, threshold), "≥"},
        {VariationTrack::smoothedColour(), "smoothed"},
        {VariationTrack::fillColour(), "accepted fill"},
        {VariationTrack::previewColour(), "preview"}};
    for (const auto& [colour, words] : entries) {
      QVERIFY2(text.contains(colour.name()), qPrintable(colour.name() + " in " + text));
      QVERIFY2(text.contains(words), qPrintable(words + " in " + text));
    }
    // The swatches are distinct colours.
    for (std::size_t i = 0; i < std::size(entries); ++i) {
      for (std::size_t j = i + 1; j < std::size(entries); ++j) {
        QVERIFY(entries[i].first != entries[j].first);
      }
    }
  }
};

CHAOREO_GUI_TEST_MAIN(VariationTrackTest)
#include "variation_track_test.moc"
