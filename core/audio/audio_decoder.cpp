#include "core/audio/audio_decoder.h"

#include <fmt/format.h>
#include <sndfile.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "core/io/file_error.h"

namespace chaoreo {

namespace {

struct SndfileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

std::string formatName(int format) {
  SF_FORMAT_INFO info{};
  info.format = format;
  if (sf_command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof(info)) != 0 || !info.name)
    return "unknown";
  return info.name;
}

// libsndfile says "Format not recognised" both for a text file and for an M4A; the user needs
// to know which. Reads the first bytes and names audio containers libsndfile cannot decode.
// `malformed`: libsndfile knew the format but could not parse the file.
std::optional<std::string> undecodableAudioFormat(const std::filesystem::path& path,
                                                  bool malformed) {
  std::array<unsigned char, 4096> head{};
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  const auto n = static_cast<std::size_t>(in.gcount());
  const auto at = [&](std::size_t offset, const char* magic) {
    const std::size_t len = std::strlen(magic);
    return offset + len <= n && std::memcmp(head.data() + offset, magic, len) == 0;
  };
  if (at(4, "ftyp")) return "an MP4/M4A container (AAC, ALAC or a video)";
  static constexpr unsigned char kAsf[] = {0x30, 0x26, 0xB2, 0x75, 0x8E, 0x66, 0xCF, 0x11};
  if (n >= 8 && std::memcmp(head.data(), kAsf, 8) == 0) return "a WMA/ASF file";
  if (at(0, "MAC ")) return "a Monkey's Audio (APE) file";
  if (at(0, "wvpk")) return "a WavPack file";
  if (at(0, "#!AMR")) return "an AMR file";
  if (at(0, ".ra\xfd")) return "a RealAudio file";
  if (at(0, "MThd")) return "a MIDI file (notes, not recorded sound)";
  if (at(0, "OggS") && !malformed) return "an Ogg file whose codec is not Vorbis, Opus or FLAC";
  if (n >= 2 && head[0] == 0xFF && (head[1] & 0xF6) == 0xF0) return "an AAC (ADTS) stream";
  if (at(0, "RIFF") && at(8, "WAVE")) {
    // The fmt chunk's format tag says which codec: 0x0001 PCM, 0x0055 MP3, 0x0045 G.726, ...
    for (std::size_t p = 12; p + 10 <= n;) {
      std::uint32_t size = 0;
      std::memcpy(&size, head.data() + p + 4, 4);
      if (std::memcmp(head.data() + p, "fmt ", 4) == 0) {
        const unsigned tag = head[p + 8] | (head[p + 9] << 8);
        // PCM, ADPCM, float, A-law, mu-law, IMA ADPCM, GSM 6.10, G.721, MP3, extensible:
        // libsndfile decodes these, so a failure is damage, not a missing codec.
        for (unsigned known : {0x0001u, 0x0002u, 0x0003u, 0x0006u, 0x0007u, 0x0011u, 0x0031u,
                               0x0040u, 0x0055u, 0xFFFEu})
          if (tag == known) return std::nullopt;
        return fmt::format(
            "a WAV file in an encoding libsndfile cannot decode (format tag 0x{:04x})", tag);
      }
      p += 8 + size + (size & 1);
    }
    return std::nullopt;
  }
  return std::nullopt;
}

struct OpenFile {
  SndfilePtr file;
  AudioFileInfo info;
};

OpenFile openAudio(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(name, 0, "audio file not found");
  if (std::filesystem::is_directory(path, ec))
    throw FileError(name, 0, "is a folder, not an audio file");

  SF_INFO sfInfo{};
  SndfilePtr file(sf_open(name.c_str(), SFM_READ, &sfInfo));
  if (!file) {
    const std::string why = sf_strerror(nullptr);
    // sf_error(nullptr) gives internal codes; the message is what libsndfile documents.
    const bool malformed = why.find("alformed") != std::string::npos;
    if (auto format = undecodableAudioFormat(path, malformed)) {
      throw FileError(name, 0,
                      fmt::format("{}: no decoder for it on this system (libsndfile: {}); convert "
                                  "it to FLAC, WAV, Ogg or MP3, e.g. ffmpeg -i IN -vn OUT.flac",
                                  *format, why));
    }
    if (malformed)
      throw FileError(name, 0,
                      fmt::format("damaged or truncated sound file (libsndfile: {})", why));
    throw FileError(name, 0,
                    fmt::format("not an audio file this system can read (libsndfile: {})", why));
  }
  OpenFile out;
  out.file = std::move(file);
  out.info.path = name;
  out.info.format = formatName(sfInfo.format & SF_FORMAT_TYPEMASK);
  out.info.encoding = formatName(sfInfo.format & SF_FORMAT_SUBMASK);
  out.info.sampleRate = sfInfo.samplerate;
  out.info.channels = sfInfo.channels;
  // Ogg reports SF_COUNT_MAX ("unknown") until read; keep 0 then.
  out.info.frames = sfInfo.frames == SF_COUNT_MAX ? 0 : sfInfo.frames;

  if (sfInfo.channels < 1 || sfInfo.channels > kMaxAudioChannels)
    throw FileError(name, 0,
                    fmt::format("{} channels; at most {} are supported (docs/limits.md)",
                                sfInfo.channels, kMaxAudioChannels));
  if (sfInfo.samplerate < kMinAudioSampleRate || sfInfo.samplerate > kMaxAudioSampleRate)
    throw FileError(name, 0,
                    fmt::format("sample rate {} Hz outside {}-{} Hz (docs/limits.md)",
                                sfInfo.samplerate, kMinAudioSampleRate, kMaxAudioSampleRate));
  return out;
}

void checkDuration(const std::string& name, std::int64_t frames, int sampleRate) {
  const double seconds = static_cast<double>(frames) / sampleRate;
  if (seconds > kMaxAudioSeconds || frames > kMaxAudioSamples)
    throw FileError(name, 0,
                    fmt::format("{:.0f} s of sound at {} Hz is over the limit of {:.0f} s and {} "
                                "samples (docs/limits.md)",
                                seconds, sampleRate, kMaxAudioSeconds, kMaxAudioSamples));
}

// libsndfile shortens a WAV/AIFF whose data chunk runs past the end of the file and only says
// so in its log ("data : 1058400 (should be 29920)"). Streamed WAVs declare 0 or 0xFFFFFFFF
// and are not truncated.
bool logSaysDataCut(SNDFILE* file) {
  std::array<char, 8192> log{};
  sf_command(file, SFC_GET_LOG_INFO, log.data(), static_cast<int>(log.size()));
  const std::string text(log.data());
  for (std::size_t p = text.find("\ndata"); p != std::string::npos;
       p = text.find("\ndata", p + 1)) {
    const std::size_t end = text.find('\n', p + 1);
    const std::string line = text.substr(p + 1, end == std::string::npos ? end : end - p - 1);
    if (line.find("should be") != std::string::npos &&
        line.find("4294967295") == std::string::npos && line.find(": 0 ") == std::string::npos)
      return true;
  }
  return false;
}

}  // namespace

AudioFileInfo probeAudioFile(const std::filesystem::path& path) {
  OpenFile open = openAudio(path);
  if (open.info.frames > 0) checkDuration(open.info.path, open.info.frames, open.info.sampleRate);
  return open.info;
}

DecodedAudio decodeAudioFile(const std::filesystem::path& path, const Progress& progress) {
  OpenFile open = openAudio(path);
  const AudioFileInfo& info = open.info;
  if (info.frames > 0) checkDuration(info.path, info.frames, info.sampleRate);
  if (logSaysDataCut(open.file.get()))
    throw FileError(info.path, 0,
                    "truncated: the file ends before the sound data its header declares");

  DecodedAudio out;
  out.info = info;
  out.sampleRate = info.sampleRate;
  if (info.frames > 0) out.samples.reserve(static_cast<std::size_t>(info.frames));

  // ~0.37 s of 44.1 kHz sound per block: decoding one takes well under 100 ms.
  constexpr sf_count_t kBlockFrames = 16384;
  std::vector<float> block(static_cast<std::size_t>(kBlockFrames) * info.channels);
  const float scale = 1.0f / static_cast<float>(info.channels);
  progress.report(0.0, "decoding");
  for (;;) {
    progress.check();
    const sf_count_t got = sf_readf_float(open.file.get(), block.data(), kBlockFrames);
    if (got <= 0) break;
    for (sf_count_t f = 0; f < got; ++f) {
      const float* frame = block.data() + f * info.channels;
      float sum = 0.0f;
      for (int c = 0; c < info.channels; ++c) sum += frame[c];
      out.samples.push_back(sum * scale);
    }
    checkDuration(info.path, static_cast<std::int64_t>(out.samples.size()), info.sampleRate);
    if (info.frames > 0)
      progress.report(std::min(1.0, static_cast<double>(out.samples.size()) / info.frames),
                      "decoding");
  }
  if (sf_error(open.file.get()) != SF_ERR_NO_ERROR)
    throw FileError(info.path, 0,
                    fmt::format("decoding failed after {:.2f} s: {}", out.durationSeconds(),
                                sf_strerror(open.file.get())));
  if (out.samples.empty())
    throw FileError(info.path, 0, "contains no sound (no samples could be decoded; truncated?)");
  // A FLAC or MP3 that stops early decodes without an error but short of the frame count its
  // header (FLAC STREAMINFO, MP3 Xing/Info) declares. 1 % slack: an MP3 without a Xing header
  // only has an estimate.
  const auto decoded = static_cast<std::int64_t>(out.samples.size());
  if (info.frames > 0 && decoded < info.frames - std::max<std::int64_t>(info.frames / 100, 4096))
    throw FileError(info.path, 0,
                    fmt::format("truncated: {:.2f} s decoded of the {:.2f} s its header declares",
                                out.durationSeconds(), info.durationSeconds()));
  out.info.frames = decoded;
  progress.report(1.0, "decoding");
  return out;
}

}  // namespace chaoreo
