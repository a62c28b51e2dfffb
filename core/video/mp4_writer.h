#pragma once
// Writes an MP4 file with one H.264 video stream (libx264 through FFmpeg's libavcodec and
// libavformat) from RGBA frames. No Qt: the editor's Export Video and `chaoreo-cli
// render-video` both feed it frames read back from OpenGL.
//
// The file is written under a temporary name beside OUT and renamed over OUT by finish():
// an interrupted or failed export never leaves a half-written OUT or damages an old one.
// Errors are FileError naming OUT.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace chaoreo {

// The most pixels one video frame may have: 3840x2160 (4K UHD). A frame this size takes
// about 1.1 GB resident and 2.0 GiB of address space to render and encode (llvmpipe and
// libx264 on 2 cores); 4096x4096 took 2.0 GB resident, 8192x8192 7.4 GB and 30 s of CPU for
// 16 frames, so each side's own bound (16..8192) is not limit enough (docs/limits.md).
inline constexpr long long kMaxVideoPixels = 3840LL * 2160LL;

struct VideoSettings {
  int width = 1280;  // pixels, even (H.264 in 4:2:0 needs even sizes)
  int height = 720;
  double fps = 30.0;  // frames per second, 1..240; 29.97 and the like are kept as a ratio
  int crf = 20;       // x264 constant quality: 0 lossless .. 51 worst; 18-23 look clean
  std::string preset = "veryfast";  // x264 speed preset; faster presets give larger files
  // The sound track to mux in (WAV, FLAC, MP3, ...; anything libavformat reads), empty for
  // none. It is re-encoded to AAC and cut to the video's length; `audioStartSeconds` is the
  // time in the sound file that plays with the video's first frame (negative: the sound
  // starts that much into the video).
  std::filesystem::path audioFile;
  double audioStartSeconds = 0.0;

  // Empty when the settings can be encoded; otherwise what is wrong ("width 1281 is odd").
  std::string validate() const;
};

// One picture to encode: 8-bit RGBA rows. `strideBytes` may be negative for bottom-up rows
// (what glReadPixels gives): then `pixels` points at the first byte of the top row.
struct RgbaFrameView {
  const std::uint8_t* pixels = nullptr;
  std::ptrdiff_t strideBytes = 0;
};

class Mp4Writer {
 public:
  // Creates the temporary file and the encoder. Throws FileError(out, ...) when the settings
  // are invalid, the encoder is missing or the folder cannot be written.
  Mp4Writer(std::filesystem::path out, const VideoSettings& settings);
  ~Mp4Writer();  // without finish(): the temporary file is removed, OUT is left as it was
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Encodes the next frame; its time is frameCount() / fps.
  void write(const RgbaFrameView& frame);
  int frameCount() const;

  // Flushes the encoder, writes the sound track and the index, and renames the file to OUT.
  void finish();

  const std::filesystem::path& path() const;
  // The codec that encodes the video ("libx264").
  std::string codecName() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace chaoreo
