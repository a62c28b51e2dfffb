// Playback runs at the clip's rate times the speed, measured against the wall clock.
#include "ui/playback/playback_controller.h"

#include <QElapsedTimer>
#include <QTest>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"

using namespace chaoreo;

class PlaybackControllerTest : public QObject {
  Q_OBJECT

 private:
  Document document_;

  // Plays for `ms` and checks every frame shown against the time it was shown at.
  void checkRate(double speed, int ms) {
    PlaybackController playback(&document_);
    playback.setLoop(false);
    playback.setSpeed(speed);
    document_.setCurrentFrame(0);
    const double frameTime = document_.frameTime();
    struct Sample {
      double seconds;
      int frame;
    };
    std::vector<Sample> samples;
    QElapsedTimer clock;
    auto connection = connect(&document_, &Document::currentFrameChanged, this, [&](int frame) {
      samples.push_back({clock.nsecsElapsed() * 1e-9, frame});
    });
    clock.start();
    playback.play();
    QTest::qWait(ms);
    playback.pause();
    disconnect(connection);
    QVERIFY2(samples.size() >= 5, "playback showed fewer than five frames");
    for (const Sample& s : samples) {
      // The frame due at that instant: the clock cannot be ahead of us, and we read it at
      // most a few milliseconds after the controller did.
      const double due = s.seconds * speed / frameTime;
      QVERIFY2(s.frame <= due + 1.0,
               qPrintable(QString("frame %1 shown at %2 s is early").arg(s.frame).arg(s.seconds)));
      QVERIFY2(s.frame >= due - 0.005 * speed / frameTime - 1.0,
               qPrintable(QString("frame %1 shown at %2 s is late").arg(s.frame).arg(s.seconds)));
    }
    const double seconds = samples.back().seconds;
    const double expected = seconds * speed / frameTime;
    QVERIFY(samples.back().frame > 0.8 * expected - 2);
  }

 private slots:
  void initTestCase() {
    document_.addClip(
        makeLoadedClip(loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"))));
    QCOMPARE(document_.frameCount(), 1197);
    QVERIFY(std::abs(document_.frameTime() - 0.008333) < 1e-6);
  }

  void playsAtTheClipRate() { checkRate(1.0, 600); }
  void quarterSpeedIsFourTimesSlower() { checkRate(0.25, 600); }
  void doubleSpeedIsTwiceAsFast() { checkRate(2.0, 400); }

  void loopsWithinTheRange() {
    PlaybackController playback(&document_);
    document_.setPlayRange({100, 130});
    playback.setLoop(true);
    playback.play();
    QCOMPARE(document_.currentFrame(), 100);
    int lowest = 10000, highest = -1;
    auto connection = connect(&document_, &Document::currentFrameChanged, this, [&](int f) {
      lowest = std::min(lowest, f);
      highest = std::max(highest, f);
    });
    QTest::qWait(700);  // 31 frames at 120 fps last 0.26 s: at least two loops
    playback.pause();
    disconnect(connection);
    QVERIFY(lowest >= 100);
    QVERIFY(highest <= 130);
    QVERIFY(highest >= 125);
    document_.setPlayRange({0, document_.frameCount() - 1});
  }

  void stopsAtTheOutPointWithoutLoop() {
    PlaybackController playback(&document_);
    document_.setPlayRange({0, 20});
    playback.setLoop(false);
    playback.setSpeed(2.0);
    playback.play();
    QTRY_VERIFY_WITH_TIMEOUT(!playback.isPlaying(), 3000);
    QCOMPARE(document_.currentFrame(), 20);
    document_.setPlayRange({0, document_.frameCount() - 1});
  }

  void speedIsClamped() {
    PlaybackController playback(&document_);
    playback.setSpeed(10.0);
    QCOMPARE(playback.speed(), PlaybackController::kMaxSpeed);
    playback.setSpeed(0.01);
    QCOMPARE(playback.speed(), PlaybackController::kMinSpeed);
  }
};

CHAOREO_GUI_TEST_MAIN(PlaybackControllerTest)
#include "playback_controller_test.moc"
