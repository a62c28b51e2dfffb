// Picture and sound stay together: the playhead follows playback's clock (the sound track's
// position when there is an audio device, the timer otherwise) over a minute of looping
// playback, and without an audio device the sound track plays on the timer and says so once.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <numbers>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"
#include "tests/ui/gui_test_main.h"
#include "ui/audio/stretched_sound_stream.h"
#include "ui/playback/playback_controller.h"
#include "ui/playback/sound_track_clock.h"

using namespace chaoreo;

namespace {

// A clock the test moves by hand, standing for the audio sink's processed time: what it
// reads is what the sound card has played.
class SinkClock final : public PlaybackClock {
 public:
  void start(double seconds, double speed) override {
    now_ = seconds;
    speed_ = speed;
    running_ = true;
  }
  void stop() override { running_ = false; }
  double seconds() const override { return now_; }
  void play(double realSeconds) {
    if (running_) now_ += realSeconds * speed_;
  }

 private:
  double now_ = 0.0;
  double speed_ = 1.0;
  bool running_ = false;
};

}  // namespace

class PlaybackSyncTest : public QObject {
  Q_OBJECT

 private:
  Document document_;

 private slots:
  void initTestCase() {
    document_.addClip(
        makeLoadedClip(loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"))));
    QCOMPARE(document_.frameCount(), 1197);  // 9.97 s at 120 fps: a minute loops six times
  }

  // 60 s of playback in uneven ticks (4-29 ms, as a busy GUI thread delivers them), looping
  // over the whole clip at 1x and 1.5x. After every tick the frame shown must be the one due
  // at the sink's time, and the playhead must read the sink's time; and the sink's time must
  // be where 60 s of sound would be, loop after loop (no drift from restarting the clock).
  void playheadFollowsTheSinkForAMinute() {
    for (double speed : {1.0, 1.5}) {
      SinkClock sink;
      PlaybackController playback(&document_);
      playback.setClock(&sink);
      playback.setLoop(true);
      playback.setSpeed(speed);
      document_.setCurrentFrame(0);
      playback.play();
      const double frameTime = document_.frameTime();
      const double loopSeconds = document_.frameCount() * frameTime;
      double played = 0.0;  // real seconds of sound played
      double worst = 0.0;   // |playhead - sink|
      double worstDrift = 0.0;
      unsigned state = 12345;
      while (played < 60.0) {
        state = state * 1103515245u + 12345u;
        const double tick = (4 + (state >> 16) % 26) * 1e-3;
        sink.play(tick);
        played += tick;
        playback.advance();
        const double shown = document_.currentFrame() * frameTime;
        const double clock = sink.seconds();
        QVERIFY2(clock - shown >= -1e-9 && clock - shown < frameTime + 1e-9,
                 qPrintable(QString("at %1 s frame %2 shown for sink time %3 s")
                                .arg(played)
                                .arg(document_.currentFrame())
                                .arg(clock)));
        worst = std::max(worst, std::abs(playback.playheadSeconds() - clock));
        // Where a minute of sound is, wrapped into the loop, computed without the controller.
        const double expected = std::fmod(played * speed, loopSeconds);
        double drift = std::abs(clock - expected);
        drift = std::min(drift, loopSeconds - drift);  // at the wrap point
        worstDrift = std::max(worstDrift, drift);
      }
      playback.pause();
      qInfo(
          "speed %.2f: 60 s, worst |playhead - sink| %.3f ms, worst drift %.3f ms, frame "
          "%.1f ms",
          speed, worst * 1e3, worstDrift * 1e3, frameTime * 1e3);
      QVERIFY(worst <= 0.020);
      QVERIFY(worstDrift <= 0.020);
    }
  }

  // At 0.5x and 2x the music comes from the pitch-keeping stretch, which a QAudioSink pulls;
  // the clock is the sink's processed time. Pulled here as a sink does (uneven reads of 4-29
  // ms of sound, each played in full), tone bursts at known sound times must be heard when
  // the clock says the sound is at them: within the Done-when's 20 ms. No device here: the
  // sink is simulated; what a real card adds (its output latency) is not measured.
  void stretchedSoundIsHeardWhenTheClockSays() {
    auto audio = std::make_shared<DecodedAudio>();
    audio->sampleRate = 44100;
    audio->samples.assign(static_cast<std::size_t>(8.0 * audio->sampleRate), 0.0f);
    const std::vector<double> bursts = {1.0, 2.5, 4.0, 6.3};
    for (const double t : bursts) {
      const auto begin = static_cast<std::size_t>(t * audio->sampleRate);
      for (std::size_t i = 0; i < 2205; ++i)
        audio->samples[begin + i] =
            0.8f * static_cast<float>(std::sin(2.0 * std::numbers::pi * 1000.0 * i / 44100.0));
    }
    for (const double speed : {0.5, 2.0}) {
      StretchedSoundStream stream(audio, 0.5, speed);
      QCOMPARE(stream.format().sampleFormat(), QAudioFormat::Float);
      QCOMPARE(stream.format().channelCount(), 1);
      std::vector<float> heard;
      unsigned state = 777;
      while (true) {
        state = state * 1103515245u + 12345u;
        const qint64 bytes = static_cast<qint64>((4 + (state >> 16) % 26) * 44.1) * 4;
        QByteArray chunk(static_cast<int>(bytes), Qt::Uninitialized);
        const qint64 got = stream.read(chunk.data(), bytes);
        if (got <= 0) break;
        const auto* samples = reinterpret_cast<const float*>(chunk.constData());
        heard.insert(heard.end(), samples, samples + got / 4);
      }
      QVERIFY(std::abs(heard.size() / 44100.0 - 7.5 / speed) < 0.1);
      std::size_t from = 0;
      for (const double t : bursts) {
        std::size_t onset = from;
        while (onset < heard.size() && std::abs(heard[onset]) < 0.27f) ++onset;
        QVERIFY2(onset < heard.size(), "a burst was lost");
        const auto processed = static_cast<qint64>(onset * 1e6 / 44100.0);
        const double clock = stream.soundSecondsAtProcessed(processed);
        qInfo("speed %.1f: burst at %.2f s heard when the clock reads %.4f s (%+.1f ms)", speed, t,
              clock, (clock - t) * 1e3);
        QVERIFY(std::abs(clock - t) <= 0.020);
        from = onset + static_cast<std::size_t>(0.3 / speed * 44100);  // past this burst
      }
    }
  }

  void withoutAnAudioDeviceTheTimerPlaysAndSaysSoOnce() {
    const auto folder = test::scratchFolder("playback-sync");
    const test::SynthTrack music = test::synthesizeTrack({.name = "click", .seconds = 4});
    SoundTrack track;
    track.saved.path = test::writeSoundFile(folder / "click.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16,
                                            music.spec.sampleRate, 1, music.samples);
    track.saved.beats = music.beatTimes;
    track.saved.durationSeconds = 4.0;
    document_.setSoundTrack(track);

    SoundTrackClock clock(&document_);
    if (clock.hasAudioDevice()) QSKIP("this machine has an audio output device");
    QSignalSpy said(&clock, &SoundTrackClock::statusMessage);
    PlaybackController playback(&document_);
    playback.setClock(&clock);
    playback.setLoop(false);
    document_.setCurrentFrame(0);
    QElapsedTimer wall;
    wall.start();
    playback.play();
    QTest::qWait(400);
    playback.advance();  // the tick a busy machine may deliver late, now
    const double shown = document_.currentFrame() * document_.frameTime();
    const double elapsed = wall.nsecsElapsed() * 1e-9;
    playback.pause();
    QVERIFY(!clock.followsSound());
    QVERIFY(shown > 0.2);
    // The timer clock kept time: the frame due, within 20 ms of the wall (a frame is 8.3 ms).
    QVERIFY2(elapsed - shown >= 0.0 && elapsed - shown <= 0.020,
             qPrintable(QString("shown %1 s after %2 s").arg(shown).arg(elapsed)));
    playback.play();
    QTest::qWait(50);
    playback.pause();
    QCOMPARE(said.count(), 1);
    QVERIFY(said.first().first().toString().contains("No audio output device"));
    document_.setSoundTrack(std::nullopt);
    std::filesystem::remove_all(folder);
  }
};

CHAOREO_GUI_TEST_MAIN(PlaybackSyncTest)
#include "playback_sync_test.moc"
