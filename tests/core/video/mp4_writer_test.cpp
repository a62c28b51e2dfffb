#include "core/video/mp4_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/io/file_error.h"
#include "core/video/queued_mp4_writer.h"
#include "tests/support/run_command.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::runCommand;
using testing::shellQuote;

class Mp4WriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("chaoreo-video-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A frame whose left half is pure red above a blue lower half, and whose right half is a grey
// level that steps with the frame number: rows, colours and order can all be checked.
std::vector<std::uint8_t> syntheticFrame(int width, int height, int index) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width * height * 4));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &rgba[static_cast<std::size_t>((y * width + x) * 4)];
      if (x < width / 2) {
        const bool top = y < height / 2;
        p[0] = top ? 220 : 20;
        p[1] = 20;
        p[2] = top ? 20 : 220;
      } else {
        p[0] = p[1] = p[2] = static_cast<std::uint8_t>((index * 10) % 250);
      }
      p[3] = 255;
    }
  }
  return rgba;
}

// `key=value` lines of ffprobe for the first video stream and the container.
std::map<std::string, std::string> probe(const fs::path& file, const std::string& streams = "v:0") {
  const auto result = runCommand(
      "ffprobe -v error -select_streams " + streams +
      " -count_frames -show_entries stream=codec_name,width,height,r_frame_rate,nb_read_frames,"
      "duration,pix_fmt,color_space -show_entries format=duration,format_name -of default=nw=1 " +
      shellQuote(file.string()));
  EXPECT_EQ(result.exitCode, 0) << result.err;
  std::map<std::string, std::string> fields;
  std::istringstream lines(result.out);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) fields.emplace(line.substr(0, eq), line.substr(eq + 1));
  }
  return fields;
}

// Frame `index` decoded by the ffmpeg program to RGB24 bytes.
std::vector<std::uint8_t> decodeFrame(const fs::path& file, int index, int width, int height) {
  const fs::path raw = file.parent_path() / "frame.rgb";
  const auto result =
      runCommand("ffmpeg -v error -y -i " + shellQuote(file.string()) + " -vf " +
                 shellQuote("select=eq(n\\," + std::to_string(index) + ")") +
                 " -frames:v 1 -f rawvideo -pix_fmt rgb24 " + shellQuote(raw.string()));
  EXPECT_EQ(result.exitCode, 0) << result.err;
  std::ifstream in(raw, std::ios::binary);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width * height * 3));
  in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  EXPECT_EQ(in.gcount(), static_cast<std::streamsize>(rgb.size()));
  return rgb;
}

void writeVideo(const fs::path& out, const VideoSettings& settings, int frames, bool bottomUp) {
  Mp4Writer writer(out, settings);
  for (int i = 0; i < frames; ++i) {
    std::vector<std::uint8_t> rgba = syntheticFrame(settings.width, settings.height, i);
    const std::ptrdiff_t stride = settings.width * 4;
    if (bottomUp) {
      // Stored as OpenGL reads it back: the last row first.
      std::vector<std::uint8_t> flipped(rgba.size());
      for (int y = 0; y < settings.height; ++y) {
        std::copy_n(&rgba[static_cast<std::size_t>(y * stride)], stride,
                    &flipped[static_cast<std::size_t>((settings.height - 1 - y) * stride)]);
      }
      writer.write({flipped.data() + (settings.height - 1) * stride, -stride});
    } else {
      writer.write({rgba.data(), stride});
    }
  }
  EXPECT_EQ(writer.frameCount(), frames);
  EXPECT_EQ(writer.codecName(), "libx264");
  writer.finish();
}

TEST_F(Mp4WriterTest, FfprobeReadsTheSizeRateFrameCountAndDuration) {
  VideoSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.fps = 25.0;
  const fs::path out = dir_ / "clip.mp4";
  writeVideo(out, settings, 50, false);
  auto info = probe(out);
  EXPECT_EQ(info["codec_name"], "h264");
  EXPECT_EQ(info["width"], "320");
  EXPECT_EQ(info["height"], "180");
  EXPECT_EQ(info["r_frame_rate"], "25/1");
  EXPECT_EQ(info["nb_read_frames"], "50");
  EXPECT_EQ(info["pix_fmt"], "yuv420p");
  EXPECT_EQ(info["color_space"], "bt709");
  EXPECT_NEAR(std::stod(info["duration"]), 2.0, 0.001);
  EXPECT_NE(info["format_name"].find("mp4"), std::string::npos);
}

TEST_F(Mp4WriterTest, AFractionalRateIsKeptAsARatio) {
  VideoSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.fps = 30000.0 / 1001.0;
  const fs::path out = dir_ / "ntsc.mp4";
  writeVideo(out, settings, 30, false);
  auto info = probe(out);
  EXPECT_EQ(info["r_frame_rate"], "30000/1001");
  EXPECT_NEAR(std::stod(info["duration"]), 1.001, 0.002);
}

TEST_F(Mp4WriterTest, DecodedPixelsKeepColoursRowsAndFrameOrder) {
  VideoSettings settings;
  settings.width = 160;
  settings.height = 96;
  settings.fps = 30.0;
  settings.crf = 12;
  for (bool bottomUp : {false, true}) {
    const fs::path out = dir_ / (bottomUp ? "bottom-up.mp4" : "top-down.mp4");
    writeVideo(out, settings, 12, bottomUp);
    for (int index : {0, 11}) {
      const std::vector<std::uint8_t> rgb =
          decodeFrame(out, index, settings.width, settings.height);
      auto at = [&](int x, int y, int c) {
        return static_cast<int>(rgb[static_cast<std::size_t>((y * settings.width + x) * 3 + c)]);
      };
      SCOPED_TRACE(out.filename().string() + " frame " + std::to_string(index));
      // Top-left red, bottom-left blue, right the frame's grey: within compression's error.
      EXPECT_NEAR(at(20, 20, 0), 220, 8);
      EXPECT_NEAR(at(20, 20, 2), 20, 8);
      EXPECT_NEAR(at(20, 76, 0), 20, 8);
      EXPECT_NEAR(at(20, 76, 2), 220, 8);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(at(120, 48, c), (index * 10) % 250, 4);
    }
  }
}

TEST_F(Mp4WriterTest, BadSettingsAreRefusedNamingTheFile) {
  VideoSettings settings;
  settings.width = 321;
  const fs::path out = dir_ / "odd.mp4";
  try {
    Mp4Writer writer(out, settings);
    FAIL() << "an odd width was accepted";
  } catch (const FileError& error) {
    EXPECT_EQ(error.path(), out.string());
    EXPECT_NE(error.problem().find("width 321 is odd"), std::string::npos) << error.problem();
  }
  settings.width = 320;
  settings.fps = 0.0;
  EXPECT_THROW(Mp4Writer(out, settings), FileError);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Mp4WriterTest, AnUnwritableFolderIsAClearError) {
  VideoSettings settings;
  const fs::path out = dir_ / "no-such-folder" / "clip.mp4";
  try {
    Mp4Writer writer(out, settings);
    FAIL() << "a missing folder was accepted";
  } catch (const FileError& error) {
    EXPECT_EQ(error.path(), out.string());
    EXPECT_NE(error.problem().find("cannot create"), std::string::npos) << error.problem();
  }
}

TEST_F(Mp4WriterTest, AnUnfinishedVideoLeavesTheOldFileAndNoTemporary) {
  const fs::path out = dir_ / "keep.mp4";
  { std::ofstream(out) << "the user's old video"; }
  VideoSettings settings;
  settings.width = 64;
  settings.height = 64;
  {
    Mp4Writer writer(out, settings);
    const std::vector<std::uint8_t> rgba = syntheticFrame(64, 64, 0);
    writer.write({rgba.data(), 64 * 4});
    // Cancelled: destroyed without finish().
  }
  std::ifstream in(out);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "the user's old video");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1) << "the temporary file was left behind";
}

// A 16-bit mono WAV of a 440 Hz tone.
void writeTone(const fs::path& path, double seconds, int rate) {
  const auto samples = static_cast<std::uint32_t>(seconds * rate);
  std::ofstream out(path, std::ios::binary);
  auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
  out.write("RIFF", 4);
  u32(36 + samples * 2);
  out.write("WAVEfmt ", 8);
  u32(16);
  u16(1);
  u16(1);
  u32(static_cast<std::uint32_t>(rate));
  u32(static_cast<std::uint32_t>(rate * 2));
  u16(2);
  u16(16);
  out.write("data", 4);
  u32(samples * 2);
  for (std::uint32_t i = 0; i < samples; ++i) {
    u16(static_cast<std::uint16_t>(
        static_cast<std::int16_t>(8000.0 * std::sin(2.0 * 3.14159265358979 * 440.0 * i / rate))));
  }
}

TEST_F(Mp4WriterTest, TheSoundTrackIsMuxedAndCutToTheVideo) {
  const fs::path tone = dir_ / "tone.wav";
  writeTone(tone, 5.0, 44100);
  VideoSettings settings;
  settings.width = 64;
  settings.height = 64;
  settings.fps = 30.0;
  settings.audioFile = tone;
  settings.audioStartSeconds = 1.0;
  const fs::path out = dir_ / "with-sound.mp4";
  writeVideo(out, settings, 60, false);  // 2 s of video from a 5 s sound
  auto audio = probe(out, "a:0");
  EXPECT_EQ(audio["codec_name"], "aac");
  EXPECT_NEAR(std::stod(audio["duration"]), 2.0, 0.05);
  auto video = probe(out);
  EXPECT_EQ(video["nb_read_frames"], "60");
}

TEST_F(Mp4WriterTest, ANegativeSoundStartDelaysTheSound) {
  const fs::path tone = dir_ / "tone.wav";
  writeTone(tone, 5.0, 44100);
  VideoSettings settings;
  settings.width = 64;
  settings.height = 64;
  settings.fps = 30.0;
  settings.audioFile = tone;
  settings.audioStartSeconds = -0.5;  // the music starts half a second into the dance
  const fs::path out = dir_ / "late-sound.mp4";
  writeVideo(out, settings, 60, false);
  const auto result = runCommand(
      "ffprobe -v error -select_streams a:0 -show_entries "
      "stream=start_time,duration -of default=nw=1 " +
      shellQuote(out.string()));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  std::map<std::string, std::string> audio;
  std::istringstream lines(result.out);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) audio.emplace(line.substr(0, eq), line.substr(eq + 1));
  }
  EXPECT_NEAR(std::stod(audio["start_time"]), 0.5, 0.03) << result.out;
  EXPECT_NEAR(std::stod(audio["duration"]), 1.5, 0.05) << result.out;
}

TEST_F(Mp4WriterTest, AnUnreadableSoundFileIsNamed) {
  const fs::path sound = dir_ / "not-sound.wav";
  { std::ofstream(sound) << "no audio here"; }
  VideoSettings settings;
  settings.audioFile = sound;
  try {
    Mp4Writer writer(dir_ / "out.mp4", settings);
    FAIL() << "a broken sound file was accepted";
  } catch (const FileError& error) {
    EXPECT_EQ(error.path(), sound.string());
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.mp4"));
}

TEST_F(Mp4WriterTest, TheQueuedWriterEncodesEveryFrameInOrderOnItsThread) {
  VideoSettings settings;
  settings.width = 160;
  settings.height = 96;
  settings.fps = 30.0;
  settings.crf = 12;
  const fs::path out = dir_ / "queued.mp4";
  {
    QueuedMp4Writer writer(out, settings, 2);
    for (int i = 0; i < 40; ++i) {
      std::vector<std::uint8_t> rgba = writer.takeBuffer();
      const std::vector<std::uint8_t> frame = syntheticFrame(160, 96, i);
      ASSERT_EQ(rgba.size(), frame.size());
      std::copy(frame.begin(), frame.end(), rgba.begin());
      writer.write({std::move(rgba), false});
    }
    writer.finish();
    EXPECT_EQ(writer.framesEncoded(), 40);
  }
  EXPECT_EQ(probe(out)["nb_read_frames"], "40");
  const std::vector<std::uint8_t> rgb = decodeFrame(out, 23, 160, 96);
  EXPECT_NEAR(rgb[static_cast<std::size_t>((48 * 160 + 120) * 3)], 230, 4);
}

TEST_F(Mp4WriterTest, ACancelledQueuedWriterLeavesNoFile) {
  VideoSettings settings;
  settings.width = 64;
  settings.height = 64;
  const fs::path out = dir_ / "cancelled.mp4";
  {
    QueuedMp4Writer writer(out, settings);
    for (int i = 0; i < 10; ++i) writer.write({syntheticFrame(64, 64, i), false});
    EXPECT_THROW(writer.write({std::vector<std::uint8_t>(10), false}), FileError);
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace chaoreo
