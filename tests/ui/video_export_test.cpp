// File -> Export Video (issue 18): the dialog's choices, and the export task renders on the
// GUI thread in batches (the event loop keeps running), writes the frames asked for, and
// Cancel leaves nothing behind.

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"
#include "tests/ui/gui_test_main.h"
#include "ui/document/document.h"
#include "ui/export/video_export_dialog.h"
#include "ui/export/video_export_task.h"
#include "ui/export/video_sound.h"

using namespace chaoreo;

namespace {

LoadedClip salsa() {
  return makeLoadedClip(loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh")));
}

VideoExportRequest request(const LoadedClip& clip, const QString& path) {
  VideoExportRequest r;
  r.clips = {clip};
  r.frameTime = clip.clip->motion.frameTime();
  r.choice.size = QSize(320, 180);
  r.choice.framesPerSecond = 24.0;
  r.choice.range = PlayRange{120, 239};  // 1 s at 120 fps
  r.path = path;
  return r;
}

}  // namespace

class VideoExportTest : public QObject {
  Q_OBJECT

 private slots:
  void dialogOffersSizesRatesAndRangesAndRefusesWhatCannotBeEncoded() {
    QTemporaryDir dir;
    VideoExportDialog dialog(
        {"take", 1200, 120.0, PlayRange{100, 339}, QSize(961, 601), dir.path(), {}});
    VideoExportChoice c = dialog.choice();
    QCOMPARE(c.size, QSize(1280, 720));
    QCOMPARE(c.framesPerSecond, 30.0);
    QCOMPARE(c.range, (PlayRange{100, 339}));  // the in/out range, when there is one
    QVERIFY(dialog.problem().isEmpty());
    QCOMPARE(dialog.path(), QDir(dir.path()).filePath("take.mp4"));

    auto* size = dialog.findChild<QComboBox*>("videoSize");
    auto* width = dialog.findChild<QSpinBox*>("videoWidth");
    auto* exportButton = dialog.findChild<QPushButton*>("videoExportButton");
    QVERIFY(size && width && exportButton);
    // "As the 3D view" rounds the view's odd size down to even numbers.
    size->setCurrentIndex(size->findData(QSize(960, 600)));
    QCOMPARE(dialog.choice().size, QSize(960, 600));
    size->setCurrentIndex(size->findData(QSize()));  // custom
    QVERIFY(width->isEnabled());
    width->setValue(641);
    QVERIFY(dialog.problem().contains("even"));
    QVERIFY(!exportButton->isEnabled());
    width->setValue(640);
    QVERIFY(exportButton->isEnabled());
    dialog.findChild<QRadioButton*>("videoWholeClip")->setChecked(true);
    QCOMPARE(dialog.choice().range, (PlayRange{0, 1199}));
    dialog.setPath(dir.filePath("take.avi"));
    QVERIFY(dialog.problem().contains(".mp4"));
    dialog.setPath(dir.filePath("missing/take.mp4"));
    QVERIFY(dialog.problem().contains("does not exist"));
  }

  void exportRendersOnTheGuiThreadInBatchesAndWritesTheFrames() {
    QTemporaryDir dir;
    const LoadedClip clip = salsa();
    const QString path = dir.filePath("salsa.mp4");
    VideoExportTask task(nullptr, request(clip, path));
    // A timer of the "window": it must keep firing while the video renders.
    int ticks = 0;
    QTimer window;
    window.setInterval(5);
    connect(&window, &QTimer::timeout, [&ticks] { ++ticks; });
    window.start();
    int progressReports = 0, lastRendered = 0;
    bool ordered = true;
    connect(&task, &VideoExportTask::progressed, [&](int rendered, int count) {
      ++progressReports;
      ordered = ordered && rendered >= lastRendered && count == 24;
      lastRendered = rendered;
    });
    ExportOutcome outcome;
    connect(&task, &VideoExportTask::finished, [&outcome](const ExportOutcome& o) { outcome = o; });
    task.start();
    task.waitUntilDone();
    QVERIFY2(outcome.error.isEmpty(), qPrintable(outcome.error));
    QVERIFY(!outcome.cancelled);
    QVERIFY(ordered);
    QCOMPARE(lastRendered, 24);
    QVERIFY(ticks >= progressReports);  // the event loop ran between batches
    QProcess probe;
    probe.start("ffprobe",
                {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                 "stream=width,height,nb_read_frames,r_frame_rate", "-of", "default=nw=1", path});
    QVERIFY(probe.waitForFinished(30000));
    const QString info = QString::fromUtf8(probe.readAllStandardOutput());
    QVERIFY2(info.contains("width=320\nheight=180\n"), qPrintable(info));
    QVERIFY2(info.contains("r_frame_rate=24/1\n"), qPrintable(info));
    QVERIFY2(info.contains("nb_read_frames=24\n"), qPrintable(info));
  }

  // The project's music goes into the video, from where the editor's playback would be at the
  // first exported frame; without its file the video is silent.
  void theProjectsSoundTrackIsMuxedFromWherePlaybackIs() {
    QTemporaryDir dir;
    const test::SynthTrack music = test::synthesizeTrack({.name = "click", .seconds = 4});
    SoundTrack track;
    track.saved.path = test::writeSoundFile(
        std::filesystem::path(dir.path().toStdString()) / "song.wav",
        SF_FORMAT_WAV | SF_FORMAT_PCM_16, music.spec.sampleRate, 1, music.samples);
    track.saved.offsetSeconds = 0.25;
    track.saved.beats = music.beatTimes;
    track.saved.durationSeconds = 4.0;
    Document document;
    const LoadedClip clip = salsa();
    document.addClip(clip);
    document.setSoundTrack(track);
    const VideoSound sound = videoSoundOf(document, PlayRange{120, 239});
    QCOMPARE(sound.file, QString::fromStdString(track.saved.path.string()));
    QCOMPARE(sound.startSeconds, 0.25 + 120 * document.frameTime());  // 120 fps: 1.25 s

    const QString path = dir.filePath("with-sound.mp4");
    VideoExportRequest r = request(clip, path);
    r.soundFile = sound.file;
    r.soundStartSeconds = sound.startSeconds;
    VideoExportTask task(nullptr, r);
    ExportOutcome outcome;
    connect(&task, &VideoExportTask::finished, [&outcome](const ExportOutcome& o) { outcome = o; });
    task.start();
    task.waitUntilDone();
    QVERIFY2(outcome.error.isEmpty(), qPrintable(outcome.error));
    QProcess probe;
    probe.start("ffprobe", {"-v", "error", "-select_streams", "a:0", "-show_entries",
                            "stream=codec_name", "-of", "default=nw=1", path});
    QVERIFY(probe.waitForFinished(30000));
    const QString info = QString::fromUtf8(probe.readAllStandardOutput());
    QVERIFY2(info.contains("codec_name=aac"), qPrintable(info));

    std::filesystem::remove(track.saved.path);
    QVERIFY(videoSoundOf(document, PlayRange{0, 10}).file.isEmpty());
  }

  void cancelLeavesTheOldFileAndNoTemporary() {
    QTemporaryDir dir;
    const LoadedClip clip = salsa();
    const QString path = dir.filePath("salsa.mp4");
    {
      QFile old(path);
      QVERIFY(old.open(QIODevice::WriteOnly));
      old.write("an older video");
    }
    VideoExportRequest r = request(clip, path);
    r.choice.range = PlayRange{0, 1100};  // long enough to be cancelled part way
    VideoExportTask task(nullptr, r);
    connect(&task, &VideoExportTask::progressed, &task, [&task](int rendered, int) {
      if (rendered > 0) task.cancel();
    });
    ExportOutcome outcome;
    connect(&task, &VideoExportTask::finished, [&outcome](const ExportOutcome& o) { outcome = o; });
    task.start();
    task.waitUntilDone();
    QVERIFY2(outcome.cancelled, qPrintable(outcome.error + outcome.summary));
    QVERIFY(!task.isRunning());
    QFile old(path);
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("an older video"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
  }

  void aFailedStartIsReportedNamingTheFile() {
    QTemporaryDir dir;
    const LoadedClip clip = salsa();
    const QString path = dir.filePath("no-folder/salsa.mp4");
    VideoExportTask task(nullptr, request(clip, path));
    ExportOutcome outcome;
    connect(&task, &VideoExportTask::finished, [&outcome](const ExportOutcome& o) { outcome = o; });
    task.start();
    task.waitUntilDone();
    QVERIFY2(outcome.error.contains("salsa.mp4"), qPrintable(outcome.error));
  }
};

CHAOREO_GUI_TEST_MAIN(VideoExportTest)
#include "video_export_test.moc"
