// A sound track in the editor as a user meets it: open the music with a clip, see its
// waveform and counts, play, scrub, drag the "1", snap a marker to a beat, undo, save and
// reopen.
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

#include "core/project/project_file.h"
#include "tests/support/corpus.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"
#include "ui/timeline/timeline_dock.h"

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

    // Scrub in the tick rows.
    const int tickY = 30;
    QTest::mousePress(ruler, Qt::LeftButton, {}, at(ruler->xForFrame(100), tickY));
    QTest::mouseMove(ruler, at(ruler->xForFrame(400), tickY));
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, at(ruler->xForFrame(400), tickY));
    QVERIFY(std::abs(document->currentFrame() - 400) <= 1);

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
