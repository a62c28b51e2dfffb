#pragma once
// Writes sound files for the audio and CLI tests with libsndfile (the library the decoder reads
// with), and scratch folders for them.

#include <sndfile.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace chaoreo::test {

// Interleaved `frames` of `channels` channels; returns the path.
inline std::filesystem::path writeSoundFile(const std::filesystem::path& path, int format,
                                            int sampleRate, int channels,
                                            const std::vector<float>& interleaved) {
  SF_INFO info{};
  info.samplerate = sampleRate;
  info.channels = channels;
  info.format = format;
  SNDFILE* file = sf_open(path.string().c_str(), SFM_WRITE, &info);
  if (!file) throw std::runtime_error(path.string() + ": " + sf_strerror(nullptr));
  const sf_count_t frames = static_cast<sf_count_t>(interleaved.size()) / channels;
  sf_writef_float(file, interleaved.data(), frames);
  sf_close(file);
  return path;
}

inline std::filesystem::path scratchFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("chaoreo-audio-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace chaoreo::test
