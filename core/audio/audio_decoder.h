#pragma once
// Reads WAV, AIFF, FLAC, Ogg/Vorbis, Ogg/Opus and MP3 through libsndfile (1.1+ decodes MP3
// with libmpg123), mixing down to mono float. No decoder of our own.
//
// Every failure is a FileError naming the file: missing or unreadable, not audio, an audio
// format this system has no decoder for (AAC/M4A, WMA, ...: the message says which and how to
// convert it), a truncated file (fewer samples than its header declares), or a file over the
// limits below (docs/limits.md).

#include <cstdint>
#include <filesystem>

#include "core/audio/decoded_audio.h"
#include "core/util/progress.h"

namespace chaoreo {

// Longest sound decoded: one hour (a whole evening's show is split into pieces anyway).
inline constexpr double kMaxAudioSeconds = 3600.0;
// Mono samples kept in memory: one hour at 48 kHz, 691 MB of floats.
inline constexpr std::int64_t kMaxAudioSamples = std::int64_t{3600} * 48000;
// Channels mixed down (libsndfile itself allows 1024; 7.1 surround is 8).
inline constexpr int kMaxAudioChannels = 64;
// Sample rates accepted, in Hz.
inline constexpr int kMinAudioSampleRate = 1000;
inline constexpr int kMaxAudioSampleRate = 384000;

// The header only: format, rate, channels, declared frames. Throws FileError.
AudioFileInfo probeAudioFile(const std::filesystem::path& path);

// Decodes the whole file. Reports progress ("decoding") per block of about 0.1 s of work and
// throws Cancelled within one block of a cancel request; throws FileError otherwise.
DecodedAudio decodeAudioFile(const std::filesystem::path& path, const Progress& progress = {});

}  // namespace chaoreo
