#include "core/audio/audio_decoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <numbers>

#include "core/io/file_error.h"
#include "tests/support/sound_files.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

class AudioDecoderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratchFolder("decoder"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Two seconds of stereo: left a 440 Hz sine at 0.5, right a constant 0.25.
  std::vector<float> stereo(int rate, double seconds = 2.0) const {
    std::vector<float> v;
    const int n = static_cast<int>(rate * seconds);
    for (int i = 0; i < n; ++i) {
      v.push_back(static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 440.0 * i / rate)));
      v.push_back(0.25f);
    }
    return v;
  }
  std::string expectError(const fs::path& path) {
    try {
      decodeAudioFile(path);
    } catch (const FileError& e) {
      EXPECT_EQ(e.path(), path.string());
      return e.problem();
    }
    ADD_FAILURE() << path << " decoded without an error";
    return {};
  }
  fs::path dir_;
};

TEST_F(AudioDecoderTest, WavIsMixedToMonoExactly) {
  const auto path = test::writeSoundFile(dir_ / "a.wav", SF_FORMAT_WAV | SF_FORMAT_FLOAT, 48000, 2,
                                         stereo(48000));
  const DecodedAudio audio = decodeAudioFile(path);
  EXPECT_EQ(audio.sampleRate, 48000);
  EXPECT_EQ(audio.info.channels, 2);
  ASSERT_EQ(audio.samples.size(), 96000u);
  EXPECT_DOUBLE_EQ(audio.durationSeconds(), 2.0);
  const std::vector<float> in = stereo(48000);
  for (std::size_t i = 0; i < audio.samples.size(); i += 997)
    EXPECT_FLOAT_EQ(audio.samples[i], (in[2 * i] + in[2 * i + 1]) / 2) << i;
  EXPECT_NE(audio.info.format.find("WAV"), std::string::npos) << audio.info.format;
}

// FLAC, Ogg/Vorbis and MP3 decode to the right length and roughly the right signal (lossy).
TEST_F(AudioDecoderTest, FlacOggAndMp3Decode) {
  struct Case {
    const char* name;
    int format;
    double tolerance;
  };
  for (const Case c : {Case{"a.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 1e-3},
                       Case{"a.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 0.05},
                       Case{"a.mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 0.05}}) {
    SCOPED_TRACE(c.name);
    const auto path = test::writeSoundFile(dir_ / c.name, c.format, 44100, 2, stereo(44100));
    const DecodedAudio audio = decodeAudioFile(path);
    EXPECT_EQ(audio.sampleRate, 44100);
    // MP3 pads with encoder delay; allow a few frames of 1152 samples.
    EXPECT_NEAR(audio.durationSeconds(), 2.0, 0.06);
    // The mean of a 0.5 sine and 0.25 is 0.125 on average; RMS of the sine part 0.25/sqrt 2.
    double mean = 0.0;
    for (std::size_t i = 4410; i < 4410 * 18; ++i) mean += audio.samples[i];
    mean /= 4410 * 17;
    EXPECT_NEAR(mean, 0.125, c.tolerance);
  }
}

TEST_F(AudioDecoderTest, ProbeReadsTheHeaderOnly) {
  const auto path = test::writeSoundFile(dir_ / "p.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_24, 22050,
                                         1, std::vector<float>(22050 * 3, 0.1f));
  const AudioFileInfo info = probeAudioFile(path);
  EXPECT_EQ(info.sampleRate, 22050);
  EXPECT_EQ(info.channels, 1);
  EXPECT_EQ(info.frames, 22050 * 3);
  EXPECT_DOUBLE_EQ(info.durationSeconds(), 3.0);
  EXPECT_EQ(info.format, "FLAC (Free Lossless Audio Codec)");
}

TEST_F(AudioDecoderTest, MissingFileAndFolderAreNamed) {
  EXPECT_EQ(expectError(dir_ / "nothing.wav"), "audio file not found");
  EXPECT_NE(expectError(dir_).find("folder"), std::string::npos);
}

TEST_F(AudioDecoderTest, TextFileIsNotAudio) {
  std::ofstream(dir_ / "notes.wav") << "these are my choreography notes, not a sound\n";
  const std::string problem = expectError(dir_ / "notes.wav");
  EXPECT_NE(problem.find("not an audio file"), std::string::npos) << problem;
}

TEST_F(AudioDecoderTest, AacInMp4NamesTheMissingCodec) {
  // The first bytes of an M4A: a 'ftyp' box with brand M4A.
  std::ofstream out(dir_ / "song.m4a", std::ios::binary);
  const char header[] =
      "\x00\x00\x00\x20"
      "ftypM4A \x00\x00\x02\x00"
      "M4A mp42isom\x00\x00\x00\x00";
  out.write(header, sizeof(header) - 1);
  out << std::string(2000, '\x11');
  out.close();
  const std::string problem = expectError(dir_ / "song.m4a");
  EXPECT_NE(problem.find("MP4/M4A"), std::string::npos) << problem;
  EXPECT_NE(problem.find("no decoder"), std::string::npos) << problem;
}

TEST_F(AudioDecoderTest, TruncatedFilesAreRefused) {
  for (const char* name : {"t.wav", "t.flac", "t.mp3"}) {
    SCOPED_TRACE(name);
    const int format = std::string(name).ends_with(".wav") ? SF_FORMAT_WAV | SF_FORMAT_PCM_16
                       : std::string(name).ends_with(".flac")
                           ? SF_FORMAT_FLAC | SF_FORMAT_PCM_16
                           : SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III;
    const auto path = test::writeSoundFile(dir_ / name, format, 44100, 2, stereo(44100, 4.0));
    fs::resize_file(path, fs::file_size(path) / 3);
    const std::string problem = expectError(path);
    EXPECT_NE(problem.find("truncated"), std::string::npos) << problem;
  }
}

TEST_F(AudioDecoderTest, TooManyChannelsIsALimit) {
  const int channels = kMaxAudioChannels + 1;
  const auto path = test::writeSoundFile(dir_ / "many.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 8000,
                                         channels, std::vector<float>(8000 * channels, 0.0f));
  const std::string problem = expectError(path);
  EXPECT_NE(problem.find("65 channels"), std::string::npos) << problem;
  EXPECT_NE(problem.find("limits.md"), std::string::npos) << problem;
}

TEST_F(AudioDecoderTest, ReportsProgressAndCancels) {
  const auto path = test::writeSoundFile(dir_ / "long.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100,
                                         1, std::vector<float>(44100 * 20, 0.2f));
  std::vector<double> fractions;
  Progress progress;
  progress.onProgress = [&](double f, std::string_view stage) {
    EXPECT_EQ(stage, "decoding");
    fractions.push_back(f);
  };
  decodeAudioFile(path, progress);
  ASSERT_GT(fractions.size(), 10u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);

  std::atomic<bool> cancel{false};
  Progress cancelling;
  cancelling.cancelRequested = &cancel;
  int calls = 0;
  cancelling.onProgress = [&](double, std::string_view) {
    if (++calls == 3) cancel = true;
  };
  EXPECT_THROW(decodeAudioFile(path, cancelling), Cancelled);
  EXPECT_LE(calls, 4);  // stopped within one block of the request
}

}  // namespace
}  // namespace chaoreo
