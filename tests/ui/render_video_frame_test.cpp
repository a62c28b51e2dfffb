// `chaoreo-cli render-video` (issue 18): a video frame is the editor's picture: a frame
// decoded by ffmpeg matches `chaoreo --screenshot --view-only` of the same clip frame within
// a small pixel tolerance, and not the screenshot of another frame.

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"

namespace {

const QString kTake = "cmu-salsa-beemsoft/60_10_scaled.bvh";  // 120 fps in its header
constexpr int kWidth = 960;
constexpr int kHeight = 540;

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

// Frame `index` of a video, decoded by the ffmpeg program to a PNG.
QImage decodedFrame(const QString& video, int index, const QString& png) {
  bool ok = false;
  run("ffmpeg",
      {"-v", "error", "-y", "-i", video, "-vf", QString("select=eq(n\\,%1)").arg(index),
       "-frames:v", "1", png},
      &ok);
  return ok ? QImage(png).convertToFormat(QImage::Format_RGB32) : QImage();
}

QImage viewScreenshot(const QString& png, int frame) {
  bool ok = false;
  run(CHAOREO_GUI,
      {"--screenshot", png, "--view-only", "--size", QString("%1x%2").arg(kWidth).arg(kHeight),
       "--frame", QString::number(frame), takePath()},
      &ok);
  return ok ? QImage(png).convertToFormat(QImage::Format_RGB32) : QImage();
}

struct Difference {
  double meanAbs = 0.0;       // per channel, 0..255
  double fractionOver = 0.0;  // pixels whose largest channel difference is over 48
};

// Over the whole picture except the heads-up text in the top-left corner (the viewer draws
// the clip's name and the time there; a video frame has no text).
Difference compare(const QImage& a, const QImage& b) {
  Difference d;
  long long pixels = 0, over = 0;
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (y < 70 && x < a.width() * 6 / 10) continue;
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      const int dr = std::abs(qRed(p) - qRed(q)), dg = std::abs(qGreen(p) - qGreen(q)),
                db = std::abs(qBlue(p) - qBlue(q));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 48) ++over;
      ++pixels;
    }
  }
  d.meanAbs = sum / (3.0 * static_cast<double>(pixels));
  d.fractionOver = static_cast<double>(over) / static_cast<double>(pixels);
  return d;
}

}  // namespace

class RenderVideoFrameTest : public QObject {
  Q_OBJECT

 private slots:
  void aVideoFrameMatchesTheViewersScreenshotOfThatFrame() {
    QTemporaryDir dir;
    const QString video = dir.filePath("salsa.mp4");
    bool ok = false;
    const int first = 600;
    run(CHAOREO_CLI,
        {"render-video", takePath(), "-o", video, "--size",
         QString("%1x%2").arg(kWidth).arg(kHeight), "--fps", "30", "--range",
         QString("%1:%2").arg(first).arg(first + 7), "--quality", "16"},
        &ok);
    QVERIFY(ok);
    const QImage decoded = decodedFrame(video, 0, dir.filePath("video-frame.png"));
    const QImage screenshot = viewScreenshot(dir.filePath("view.png"), first);
    QVERIFY(!decoded.isNull() && !screenshot.isNull());
    QCOMPARE(decoded.size(), QSize(kWidth, kHeight));
    QCOMPARE(screenshot.size(), QSize(kWidth, kHeight));
    const Difference same = compare(decoded, screenshot);
    qInfo("video frame 0 vs screenshot of frame %d: mean |diff| %.2f, %.3f%% of pixels over 48",
          first, same.meanAbs, 100.0 * same.fractionOver);
    QVERIFY2(same.meanAbs < 3.0, qPrintable(QString::number(same.meanAbs)));
    QVERIFY2(same.fractionOver < 0.005, qPrintable(QString::number(same.fractionOver)));
    // The comparison can tell frames apart: half a second later the dancer has moved.
    const QImage later = viewScreenshot(dir.filePath("later.png"), first + 60);
    QVERIFY(!later.isNull());
    const Difference other = compare(decoded, later);
    qInfo("video frame 0 vs screenshot of frame %d: mean |diff| %.2f, %.3f%% of pixels over 48",
          first + 60, other.meanAbs, 100.0 * other.fractionOver);
    QVERIFY(other.fractionOver > 4 * same.fractionOver + 0.002);
  }
};

CHAOREO_GUI_TEST_MAIN(RenderVideoFrameTest)
#include "render_video_frame_test.moc"
