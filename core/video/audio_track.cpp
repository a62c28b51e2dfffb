#include "core/video/audio_track.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/audio_fifo.h>
#include <libavutil/channel_layout.h>
#include <libswresample/swresample.h>
}

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/io/file_error.h"

namespace chaoreo {
namespace {

constexpr int kSampleRate = 48000;

std::string avErrorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct AudioTrackEncoder::State {
  std::filesystem::path file;
  AVFormatContext* input = nullptr;
  AVFormatContext* output = nullptr;
  AVCodecContext* decoder = nullptr;
  AVCodecContext* encoder = nullptr;
  SwrContext* resampler = nullptr;
  AVAudioFifo* fifo = nullptr;
  AVFrame* decoded = nullptr;
  AVFrame* chunk = nullptr;
  AVPacket* packet = nullptr;
  AVStream* stream = nullptr;
  int inputStream = -1;
  std::int64_t skipSamples = 0;     // resampled samples before the start time, still to drop
  std::int64_t encodedSamples = 0;  // samples handed to the AAC encoder so far
  bool inputDone = false;
  bool flushed = false;

  [[noreturn]] void fail(const std::string& problem) const {
    throw FileError(file.string(), 0, problem);
  }
  void check(int code, const char* what) const {
    if (code < 0) fail(fmt::format("{}: {}", what, avErrorText(code)));
  }

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&chunk);
    av_frame_free(&decoded);
    if (fifo) av_audio_fifo_free(fifo);
    swr_free(&resampler);
    avcodec_free_context(&encoder);
    avcodec_free_context(&decoder);
    avformat_close_input(&input);
  }

  void writePackets() {
    for (;;) {
      const int got = avcodec_receive_packet(encoder, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "sound encoder failed");
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(output, packet), "cannot write the sound track");
    }
  }

  // Decodes one more packet of the sound file into the FIFO; false at its end.
  bool decodeMore() {
    while (!inputDone) {
      const int read = av_read_frame(input, packet);
      if (read == AVERROR_EOF) {
        inputDone = true;
        avcodec_send_packet(decoder, nullptr);
      } else {
        check(read, "cannot read the sound");
        if (packet->stream_index != inputStream) {
          av_packet_unref(packet);
          continue;
        }
        const int sent = avcodec_send_packet(decoder, packet);
        av_packet_unref(packet);
        if (sent < 0 && sent != AVERROR(EAGAIN)) check(sent, "cannot decode the sound");
      }
      bool any = false;
      while (avcodec_receive_frame(decoder, decoded) >= 0) {
        resample(decoded->extended_data, decoded->nb_samples);
        av_frame_unref(decoded);
        any = true;
      }
      if (any) return true;
    }
    resample(nullptr, 0);  // what the resampler still holds
    return false;
  }

  void resample(std::uint8_t** data, int samples) {
    const int room = swr_get_out_samples(resampler, samples);
    if (room <= 0) return;
    std::uint8_t** planes = nullptr;
    check(av_samples_alloc_array_and_samples(&planes, nullptr, 2, room, encoder->sample_fmt, 0),
          "out of memory resampling");
    const int made =
        swr_convert(resampler, planes, room, const_cast<const std::uint8_t**>(data), samples);
    int offset = 0;
    int kept = std::max(made, 0);
    if (skipSamples > 0) {
      const int drop = static_cast<int>(std::min<std::int64_t>(skipSamples, kept));
      skipSamples -= drop;
      offset = drop;
      kept -= drop;
    }
    if (kept > 0) {
      const int bytes = av_get_bytes_per_sample(encoder->sample_fmt);
      void* shifted[2] = {planes[0] + offset * bytes, planes[1] + offset * bytes};
      av_audio_fifo_write(fifo, shifted, kept);
    }
    av_freep(&planes[0]);
    av_freep(&planes);
    if (made < 0) check(made, "cannot resample the sound");
  }

  void encodeChunk(int samples) {
    av_frame_unref(chunk);
    chunk->nb_samples = samples;
    chunk->format = encoder->sample_fmt;
    chunk->sample_rate = kSampleRate;
    check(av_channel_layout_copy(&chunk->ch_layout, &encoder->ch_layout), "sound layout");
    check(av_frame_get_buffer(chunk, 0), "out of memory for sound");
    av_audio_fifo_read(fifo, reinterpret_cast<void**>(chunk->data), samples);
    chunk->pts = encodedSamples;
    encodedSamples += samples;
    check(avcodec_send_frame(encoder, chunk), "sound encoder refused samples");
    writePackets();
  }
};

AudioTrackEncoder::AudioTrackEncoder(const std::filesystem::path& soundFile, double startSeconds,
                                     AVFormatContext& output)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.file = soundFile;
  s.output = &output;
  s.check(avformat_open_input(&s.input, soundFile.c_str(), nullptr, nullptr), "cannot open");
  s.check(avformat_find_stream_info(s.input, nullptr), "cannot read the sound's format");
  const AVCodec* decoderCodec = nullptr;
  s.inputStream = av_find_best_stream(s.input, AVMEDIA_TYPE_AUDIO, -1, -1, &decoderCodec, 0);
  if (s.inputStream < 0 || !decoderCodec) s.fail("has no sound stream FFmpeg can decode");
  s.decoder = avcodec_alloc_context3(decoderCodec);
  s.check(avcodec_parameters_to_context(s.decoder, s.input->streams[s.inputStream]->codecpar),
          "cannot set up the sound decoder");
  s.check(avcodec_open2(s.decoder, decoderCodec, nullptr), "cannot open the sound decoder");

  const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
  if (!aac) s.fail("FFmpeg's libavcodec has no AAC encoder");
  s.encoder = avcodec_alloc_context3(aac);
  s.encoder->sample_rate = kSampleRate;
  s.encoder->sample_fmt = AV_SAMPLE_FMT_FLTP;  // the native AAC encoder's only format
  s.encoder->bit_rate = 192000;
  s.encoder->time_base = AVRational{1, kSampleRate};
  av_channel_layout_default(&s.encoder->ch_layout, 2);
  if (output.oformat->flags & AVFMT_GLOBALHEADER) s.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  s.check(avcodec_open2(s.encoder, aac, nullptr), "cannot open the AAC encoder");
  s.stream = avformat_new_stream(&output, nullptr);
  if (!s.stream) s.fail("out of memory adding the sound stream");
  s.stream->time_base = s.encoder->time_base;
  s.check(avcodec_parameters_from_context(s.stream->codecpar, s.encoder), "sound parameters");

  AVChannelLayout inLayout{};
  if (s.decoder->ch_layout.order == AV_CHANNEL_ORDER_UNSPEC ||
      s.decoder->ch_layout.nb_channels == 0)
    av_channel_layout_default(&inLayout, std::max(s.decoder->ch_layout.nb_channels, 1));
  else
    s.check(av_channel_layout_copy(&inLayout, &s.decoder->ch_layout), "sound layout");
  s.check(
      swr_alloc_set_opts2(&s.resampler, &s.encoder->ch_layout, s.encoder->sample_fmt, kSampleRate,
                          &inLayout, s.decoder->sample_fmt, s.decoder->sample_rate, 0, nullptr),
      "cannot set up resampling");
  av_channel_layout_uninit(&inLayout);
  s.check(swr_init(s.resampler), "cannot set up resampling");
  s.fifo = av_audio_fifo_alloc(s.encoder->sample_fmt, 2, 4096);
  s.decoded = av_frame_alloc();
  s.chunk = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.fifo || !s.decoded || !s.chunk || !s.packet) s.fail("out of memory for sound");
  // A positive start skips into the sound; a negative one delays it (its first packet's
  // time is later than the video's first frame).
  const std::int64_t start = std::llround(startSeconds * kSampleRate);
  s.skipSamples = std::max<std::int64_t>(start, 0);
  s.encodedSamples = std::max<std::int64_t>(-start, 0);
}

AudioTrackEncoder::~AudioTrackEncoder() = default;

void AudioTrackEncoder::writeUntil(double seconds, bool last) {
  State& s = *state_;
  if (s.flushed) return;
  const std::int64_t wanted = static_cast<std::int64_t>(std::llround(seconds * kSampleRate));
  const int frameSize = s.encoder->frame_size > 0 ? s.encoder->frame_size : 1024;
  while (s.encodedSamples + frameSize <= wanted) {
    while (av_audio_fifo_size(s.fifo) < frameSize && s.decodeMore()) {
    }
    const int available = av_audio_fifo_size(s.fifo);
    if (available == 0) break;  // the sound ended before the video
    s.encodeChunk(std::min(frameSize, available));
    if (available < frameSize) break;
  }
  if (!last) return;
  const std::int64_t rest = wanted - s.encodedSamples;
  if (rest > 0) {
    while (av_audio_fifo_size(s.fifo) < rest && s.decodeMore()) {
    }
    const int tail = static_cast<int>(std::min<std::int64_t>(rest, av_audio_fifo_size(s.fifo)));
    if (tail > 0) s.encodeChunk(tail);
  }
  s.check(avcodec_send_frame(s.encoder, nullptr), "cannot flush the sound encoder");
  s.writePackets();
  s.flushed = true;
}

}  // namespace chaoreo
