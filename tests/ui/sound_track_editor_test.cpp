// A sound track in the editor as a user meets it: open the music with a clip, see its
// waveform and counts, play, scrub, drag the "1", snap a marker to a beat and name it, undo,
// save and reopen.
#include <QAudioDevice>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMediaDevices>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <cmath>
#include <set>

#include "core/project/project_file.h"
#include "tests/support/corpus.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/audio/decoded_sound_track.h"
#include "ui/audio/scrub_player.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/workflow/variation_track_dock.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness
namespace fs = std::filesystem;

namespace {

void openClip(MainWindow& window) {
  window.openFiles({QString::fromStdString(
      testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh").string())});
  QTRY_VERIFY_WITH_TIMEOUT(!window.loader()->isBusy(), 20000);
}

QPoint at(double x, int y) {
  return {static_cast<int>(std::lround(x)), y};
}

}  // namespace

class SoundTrackEditorTest : public QObject {
  Q_OBJECT

 private:
  testing::ScratchSettings dir_{"sound_track_editor_test"};
  fs::path wav_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // 12 s of clicks at 120 bpm, the first beat at 0.5 s.
    const test::SynthTrack music =
        test::synthesizeTrack({.name = "click", .bpm = 120, .seconds = 12});
    wav_ = test::writeSoundFile(fs::path(dir_.path().toStdString()) / "song.wav",
                                SF_FORMAT_WAV | SF_FORMAT_PCM_16, music.spec.sampleRate, 1,
                                music.samples);
  }

  void openPlayScrubMoveTheOneSnapSaveReopen() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    openClip(window);
    Document* document = window.document();
    QStringList errors;
    window.soundLoader()->showError = [&errors](const QString& t, const QString& m) {
      errors << t + ": " + m;
    };

    // Open Sound Track: one undoable edit, with beats, tempo and a waveform.
    const int stepsBefore = document->undoStack()->count();
    window.soundLoader()->open(QString::fromStdString(wav_.string()));
    window.soundLoader()->waitUntilIdle();
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
    QVERIFY(document->soundTrack());
    const SoundTrack opened = *document->soundTrack();
    QVERIFY(opened.waveform && !opened.waveform->empty());
    QVERIFY2(std::abs(opened.saved.tempoBpm - 120.0) < 2.4,
             qPrintable(QString("tempo %1").arg(opened.saved.tempoBpm)));
    QVERIFY(opened.saved.beats.size() >= 15);  // 23 clicks; the tracker may miss the first few
    QCOMPARE(document->undoStack()->count(), stepsBefore + 1);
    TimelineRuler* ruler = window.timeline()->ruler();
    QVERIFY(ruler->showsCounts());
    document->undoStack()->undo();
    QVERIFY(!document->soundTrack());
    document->undoStack()->redo();
    QVERIFY(document->soundTrack() && document->soundTrack()->waveform == opened.waveform);

    // Play: the playhead moves; with no audio device the status bar says it plays on the timer.
    document->setCurrentFrame(0);
    window.playback()->play();
    const QString said = window.statusBar()->currentMessage();
    QTest::qWait(300);
    window.playback()->pause();
    QVERIFY(document->currentFrame() > 10);
    if (QMediaDevices::audioOutputs().isEmpty())
      QVERIFY2(said.contains("No audio output"), qPrintable(said));

    // Scrub in the tick rows. Snippets of the music are heard while dragging (here, what
    // would go to the sound card is recorded: this machine has none): the first drag starts
    // decoding the song, and once it is there each move plays the sound at the playhead, at
    // most one 80 ms snippet per 80 ms.
    struct Heard {
      std::size_t samples;
      int rate;
      double soundSeconds;
    };
    std::vector<Heard> heard;
    ruler->scrubPlayer()->play = [&heard](std::vector<float> samples, int rate, double t) {
      heard.push_back({samples.size(), rate, t});
    };
    const int tickY = 30;
    QTest::mousePress(ruler, Qt::LeftButton, {}, at(ruler->xForFrame(100), tickY));
    QTest::mouseMove(ruler, at(ruler->xForFrame(400), tickY));
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, at(ruler->xForFrame(400), tickY));
    QVERIFY(std::abs(document->currentFrame() - 400) <= 1);
    ruler->scrubPlayer()->decoded()->waitUntilDecoded();
    QVERIFY(ruler->scrubPlayer()->decoded()->audio());
    heard.clear();
    QTest::mousePress(ruler, Qt::LeftButton, {}, at(ruler->xForFrame(200), tickY));
    for (const int frame : {210, 220, 230}) {  // fast: within one snippet's time
      QTest::mouseMove(ruler, at(ruler->xForFrame(frame), tickY));
    }
    QTest::qWait(100);
    QTest::mouseMove(ruler, at(ruler->xForFrame(300), tickY));
    QTest::qWait(100);
    QTest::mouseMove(ruler, at(ruler->xForFrame(300), tickY));  // held still: silence
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, at(ruler->xForFrame(300), tickY));
    // Two; a loaded machine may deliver the fast moves further apart.
    QVERIFY2(heard.size() >= 2 && heard.size() <= 5, qPrintable(QString::number(heard.size())));
    QCOMPARE(heard.front().soundSeconds,
             ruler->frameAtX(ruler->xForFrame(200)) * document->frameTime());
    QCOMPARE(heard.back().soundSeconds,
             ruler->frameAtX(ruler->xForFrame(300)) * document->frameTime());
    for (const Heard& h : heard) QCOMPARE(h.samples, static_cast<std::size_t>(0.08 * h.rate));

    // Drag the first "1" to frame 600 (5 s): the music slides under the dance.
    const int one = document->soundTrack()->saved.oneBeat;
    const int stepsBeforeDrag = document->undoStack()->count();
    const QPoint target = at(ruler->xForFrame(600), ruler->countRowY());
    QTest::mousePress(ruler, Qt::LeftButton, {}, at(ruler->xForBeat(one), ruler->countRowY()));
    QTest::mouseMove(ruler, at(ruler->xForFrame(300), ruler->countRowY()));
    QTest::mouseMove(ruler, target);
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, target);
    const double frameTime = document->frameTime();
    const double expectedOffset =
        opened.saved.beats[static_cast<std::size_t>(one)] - ruler->frameAtX(target.x()) * frameTime;
    QCOMPARE(document->undoStack()->count(), stepsBeforeDrag + 1);  // one step for the drag
    QVERIFY2(std::abs(document->soundTrack()->saved.offsetSeconds - expectedOffset) < 1e-9,
             qPrintable(QString("offset %1, expected %2")
                            .arg(document->soundTrack()->saved.offsetSeconds)
                            .arg(expectedOffset)));
    QVERIFY(std::abs(expectedOffset) > 0.5);  // it really moved
    document->undoStack()->undo();
    QCOMPARE(document->soundTrack()->saved.offsetSeconds, 0.0);
    document->undoStack()->redo();
    QCOMPARE(document->soundTrack()->saved.offsetSeconds, expectedOffset);
    QVERIFY(document->soundTrack()->waveform);  // moving the music keeps its waveform

    // A marker added near a beat lands on the beat's frame.
    const BeatGrid grid = document->soundTrack()->beatGrid();
    const int beatFrame = static_cast<int>(std::lround(grid.danceTime(one) / frameTime));
    document->setCurrentFrame(beatFrame + 6);  // 50 ms late
    window.actions().addMarker->trigger();
    QCOMPARE(document->markers().size(), std::size_t{1});
    QCOMPARE(document->markers().front().frame, beatFrame);

    // Named by a double-click on its flag: one undo step, the name drawn in the flag.
    QStringList asked;
    ruler->askMarkerName = [&asked](const QString&, const QString& current) {
      asked << current;
      return std::optional<QString>(" turn ");
    };
    const int stepsBeforeName = document->undoStack()->count();
    const QPoint flag = ruler->markerFlag(0).center().toPoint();
    QCOMPARE(ruler->markerAt(flag), 0);
    QTest::mouseDClick(ruler, Qt::LeftButton, {}, flag);
    QCOMPARE(asked, QStringList{"M1"});
    QCOMPARE(document->markers().front().label, QString("turn"));  // trimmed
    QCOMPARE(document->markers().front().frame, beatFrame);
    QCOMPARE(document->undoStack()->count(), stepsBeforeName + 1);
    QVERIFY(ruler->markerFlag(0).width() > ruler->fontMetrics().horizontalAdvance("turn"));
    document->undoStack()->undo();
    QCOMPARE(document->markers().front().label, QString("M1"));
    document->undoStack()->redo();
    QCOMPARE(document->markers().front().label, QString("turn"));

    // So does the in point.
    window.actions().setInPoint->trigger();
    QCOMPARE(document->playRange().in, beatFrame);
    document->undoStack()->undo();

    // A typed tempo replaces the beats by a steady grid; the "1" stays; undo brings them back.
    auto* tempo = window.timeline()->findChild<QDoubleSpinBox*>("TempoField");
    QVERIFY(tempo && tempo->isEnabled());
    const double oneAt = document->soundTrack()->saved.beats[static_cast<std::size_t>(one)];
    tempo->setValue(100.0);
    const ProjectSoundTrack& typed = document->soundTrack()->saved;
    QCOMPARE(typed.beatSource, std::string("typed"));
    QCOMPARE(typed.tempoBpm, 100.0);
    QVERIFY(std::abs(typed.beats[static_cast<std::size_t>(typed.oneBeat)] - oneAt) < 1e-9);
    QVERIFY(std::abs(typed.beats[1] - typed.beats[0] - 0.6) < 1e-9);
    document->undoStack()->undo();
    QCOMPARE(document->soundTrack()->saved.beats, opened.saved.beats);

    // Tapping five beats 0.4 s apart sets 150 bpm once the taps stop: one undo step.
    auto* tap = window.timeline()->findChild<QToolButton*>("TapTempo");
    QVERIFY(tap);
    const int stepsBeforeTaps = document->undoStack()->index();
    for (int i = 0; i < 5; ++i) {
      if (i > 0) QTest::qWait(400);
      tap->click();
    }
    QTRY_COMPARE_WITH_TIMEOUT(document->soundTrack()->saved.beatSource, std::string("tapped"),
                              4000);
    QVERIFY2(std::abs(document->soundTrack()->saved.tempoBpm - 150.0) < 15.0,  // a busy machine
             qPrintable(QString("tapped %1 bpm").arg(document->soundTrack()->saved.tempoBpm)));
    QCOMPARE(document->undoStack()->index(), stepsBeforeTaps + 1);
    document->undoStack()->undo();
    QCOMPARE(document->soundTrack()->saved.beats, opened.saved.beats);

    // Saved and reopened: the music, where it was moved to, and its waveform again.
    const QString projectPath = dir_.filePath("with-music.chaoreo");
    QVERIFY(window.project()->save(projectPath));
    MainWindow reopened(MainWindow::Options{.useSettings = false});
    reopened.show();
    QVERIFY(reopened.project()->open(projectPath));
    QVERIFY(reopened.document()->soundTrack());
    QCOMPARE(reopened.document()->soundTrack()->saved.path, wav_);
    QCOMPARE(reopened.document()->soundTrack()->saved.offsetSeconds, expectedOffset);
    QCOMPARE(reopened.document()->soundTrack()->saved.beats, opened.saved.beats);
    reopened.soundLoader()->waitUntilIdle();
    QVERIFY(reopened.document()->soundTrack()->waveform);
    QVERIFY(!reopened.document()->isModified());  // the waveform arriving is not an edit
    // The named marker, on its beat.
    const std::vector<TimelineMarker> named = {{beatFrame, "turn"}};
    QVERIFY2(reopened.document()->markers() == named, "the reopened clip lost its named marker");
  }

  // A variation made off the music: its selected transitions moved onto the beats, as one
  // undo step; every one moved lands on a beat frame, and the dance keeps its length.
  void snapSelectedTransitionsToBeats() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    openClip(window);
    Document* document = window.document();
    // 15 s of clicks at 150 bpm (a beat every 48 frames of the take's 120), longer than the
    // take's 10 s.
    const test::SynthTrack music =
        test::synthesizeTrack({.name = "click", .bpm = 150, .seconds = 15});
    const fs::path song = test::writeSoundFile(fs::path(dir_.path().toStdString()) / "fast.wav",
                                               SF_FORMAT_WAV | SF_FORMAT_PCM_16,
                                               music.spec.sampleRate, 1, music.samples);
    window.soundLoader()->open(QString::fromStdString(song.string()));
    window.soundLoader()->waitUntilIdle();
    QVERIFY(document->soundTrack() && document->soundTrack()->saved.beats.size() > 20);
    QAction* snap = window.variationTrackDock()->snapToBeats();
    QVERIFY(!snap->isEnabled());  // no variation yet

    QVERIFY(window.workflow()->generateVariation());
    window.workflow()->waitForTask();
    QCOMPARE(document->variationCount(), 1);
    const ProjectVariation before = document->variation(0).variation;
    const int n = static_cast<int>(before.order.size());
    const std::vector<BeatFrame> beats =
        beatFrames(document->soundTrack()->beatGrid(), document->frameTime(), n);
    std::set<int> beatSet;
    for (const BeatFrame& b : beats) beatSet.insert(b.frame);
    const int period = beats.at(beats.size() / 2 + 1).frame - beats.at(beats.size() / 2).frame;
    QVERIFY(period >= 45 && period <= 51);
    // Selected: the transitions off the beat whose nearest beat lies between their
    // neighbours and is no other selected one's (the attractor also cuts a few frames apart,
    // where no beat fits between two cuts, and two seams cannot share a beat).
    const auto& t = before.transitions;
    std::vector<std::pair<int, int>> candidates;  // (position in the list, nearest beat)
    for (std::size_t k = 0; k < t.size(); ++k) {
      const int previous = k == 0 ? 0 : t[k - 1].index;
      const int next = k + 1 == t.size() ? n : t[k + 1].index;
      const int i = t[k].index;
      const auto above = beatSet.lower_bound(i);
      int nearest = above == beatSet.end() ? -1 : *above;
      if (above != beatSet.begin() && (nearest < 0 || i - *std::prev(above) < nearest - i))
        nearest = *std::prev(above);
      if (nearest != i && nearest > previous && nearest < next &&
          std::abs(nearest - i) <= period / 2 + 1)
        candidates.emplace_back(static_cast<int>(k), nearest);
    }
    std::vector<int> selected;  // positions in the transition list
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const bool shared =
          (c > 0 && candidates[c - 1].second == candidates[c].second) ||
          (c + 1 < candidates.size() && candidates[c + 1].second == candidates[c].second);
      if (!shared) selected.push_back(candidates[c].first);
    }
    QVERIFY2(selected.size() >= 3, qPrintable(QString("%1 selected").arg(selected.size())));
    std::vector<int> frames;
    for (int k : selected) frames.push_back(t[static_cast<std::size_t>(k)].index);
    document->setSelectedTransitions(frames);
    QVERIFY(snap->isEnabled());

    QString said;
    connect(window.workflow(), &WorkflowController::statusMessage, this,
            [&said](const QString& m) { said = m; });
    const int steps = document->undoStack()->count();
    snap->trigger();
    QCOMPARE(document->undoStack()->count(), steps + 1);
    QVERIFY2(said.startsWith(QString("%1 transitions moved onto beats").arg(selected.size())),
             qPrintable(said));
    const ProjectVariation& after = document->variation(0).variation;
    QCOMPARE(after.order.size(), before.order.size());
    QCOMPARE(after.transitions.size(), before.transitions.size());
    // Each selected one on a beat, within half a beat of where it was; the others where they
    // were. The jump keeps its source frames' gap (from and to shift together).
    for (std::size_t k = 0; k < t.size(); ++k) {
      const ProjectTransition& was = t[k];
      const ProjectTransition& now = after.transitions[k];
      const bool chosen =
          std::find(selected.begin(), selected.end(), static_cast<int>(k)) != selected.end();
      if (!chosen) {
        QCOMPARE(now.index, was.index);
        continue;
      }
      QVERIFY2(beatSet.count(now.index), qPrintable(QString("frame %1").arg(now.index)));
      QVERIFY(std::abs(now.index - was.index) <= period / 2 + 1);
      QCOMPARE(now.to - now.from, was.to - was.from);
    }
    // The moved seams stay selected; the dance shown plays the new order where it changed
    // (a joint's rotation is its source frame's, whatever the floor placement).
    QCOMPARE(document->selectedTransitions().size(), selected.size());
    const auto shown = document->clip(document->shownVariationClip()).clip;
    const auto source = document->sourceClip(after.sourceClip);
    int changed = 0;
    for (const int k : selected) {
      const int a = t[static_cast<std::size_t>(k)].index;
      const int b = after.transitions[static_cast<std::size_t>(k)].index;
      for (int f = std::min(a, b); f < std::max(a, b); ++f) {
        QVERIFY(after.order[f] != before.order[f]);
        QVERIFY(shown->motion.rotation(1, f).isApprox(source->motion.rotation(1, after.order[f])));
        ++changed;
      }
    }
    QVERIFY(changed > 0);

    // Undo puts the attractor's cuts back.
    const std::vector<int> snappedOrder = after.order;
    document->undoStack()->undo();
    QCOMPARE(document->variation(0).variation.order, before.order);
    QCOMPARE(document->variation(0).variation.transitions, before.transitions);
    document->undoStack()->redo();
    QCOMPARE(document->variation(0).variation.order, snappedOrder);

    // Saved and reopened, the dance keeps its cuts on the beat.
    const QString projectPath = dir_.filePath("snapped.chaoreo");
    QVERIFY(window.project()->save(projectPath));
    MainWindow reopened(MainWindow::Options{.useSettings = false});
    reopened.show();
    QVERIFY(reopened.project()->open(projectPath));
    QCOMPARE(reopened.document()->variationCount(), 1);
    QCOMPARE(reopened.document()->variation(0).variation.order, snappedOrder);
  }

  void aFileThatIsNotSoundSaysSoAndChangesNothing() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    openClip(window);
    QStringList errors;
    window.soundLoader()->showError = [&errors](const QString& t, const QString& m) {
      errors << t + ": " + m;
    };
    const QString text = dir_.filePath("notes.wav");
    QFile file(text);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("these are not samples\n");
    file.close();
    window.soundLoader()->open(text);
    window.soundLoader()->waitUntilIdle();
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.first().contains("notes.wav"), qPrintable(errors.first()));
    QVERIFY(!window.document()->soundTrack());
    QVERIFY(!window.document()->isModified());
  }
};

CHAOREO_GUI_TEST_MAIN(SoundTrackEditorTest)
#include "sound_track_editor_test.moc"
