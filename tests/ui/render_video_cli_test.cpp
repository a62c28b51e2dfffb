// `chaoreo-cli render-video` (issue 18): the video of a salsa take has the duration, rate and
// size asked for (ffprobe); bad arguments are errors naming the file, and leave no file.

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"

namespace {

const QString kTake = "cmu-salsa-beemsoft/60_10_scaled.bvh";  // 120 fps in its header

QString takePath() {
  return QString::fromStdString(chaoreo::testing::corpusFile(kTake.toStdString()).string());
}

// Runs a program; returns its stdout, failing the test (with stderr) on a non-zero exit.
QString run(const QString& program, const QStringList& arguments, bool* ok) {
  QProcess process;
  process.start(program, arguments);
  *ok = process.waitForFinished(120000) && process.exitStatus() == QProcess::NormalExit &&
        process.exitCode() == 0;
  if (!*ok) {
    qWarning().noquote() << program << arguments.join(' ') << "failed:\n"
                         << process.readAllStandardError();
  }
  return QString::fromUtf8(process.readAllStandardOutput());
}

}  // namespace

class RenderVideoCliTest : public QObject {
  Q_OBJECT

 private slots:
  void ffprobeReadsTheRequestedDurationRateAndSize() {
    QTemporaryDir dir;
    const QString video = dir.filePath("salsa.mp4");
    bool ok = false;
    // Frames 240..479 at 120 fps: 2 s, at 24 fps: 48 frames.
    run(CHAOREO_CLI,
        {"render-video", takePath(), "-o", video, "--size", "480x270", "--fps", "24", "--range",
         "240:479"},
        &ok);
    QVERIFY(ok);
    const QString probe =
        run("ffprobe",
            {"-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
             "stream=codec_name,width,height,r_frame_rate,nb_read_frames:format=duration", "-of",
             "default=nw=1", video},
            &ok);
    QVERIFY(ok);
    QVERIFY2(probe.contains("codec_name=h264\n"), qPrintable(probe));
    QVERIFY2(probe.contains("width=480\n"), qPrintable(probe));
    QVERIFY2(probe.contains("height=270\n"), qPrintable(probe));
    QVERIFY2(probe.contains("r_frame_rate=24/1\n"), qPrintable(probe));
    QVERIFY2(probe.contains("nb_read_frames=48\n"), qPrintable(probe));
    const qsizetype at = probe.indexOf("duration=");
    QVERIFY(at >= 0);
    QCOMPARE(probe.mid(at + 9).section('\n', 0, 0).toDouble(), 2.0);
  }

  void badArgumentsAreClearErrorsAndLeaveNoFile() {
    QTemporaryDir dir;
    const QString video = dir.filePath("odd.mp4");
    QProcess process;
    process.start(CHAOREO_CLI, {"render-video", takePath(), "-o", video, "--size", "641x360"});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 1);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    QVERIFY2(err.contains("odd.mp4") && err.contains("width 641 is odd"), qPrintable(err));
    process.start(CHAOREO_CLI, {"render-video", takePath(), "-o", video, "--range", "5000:6000"});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 1);
    QVERIFY(
        QString::fromUtf8(process.readAllStandardError()).contains("outside the clip's frames"));
    QVERIFY(QDir(dir.path()).isEmpty());
  }
};

CHAOREO_GUI_TEST_MAIN(RenderVideoCliTest)
#include "render_video_cli_test.moc"
