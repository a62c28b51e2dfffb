#include "core/video/mp4_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <system_error>

#include "core/io/file_error.h"
#include "core/video/audio_track.h"

namespace chaoreo {
namespace {

std::string avErrorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct ScaleDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};

}  // namespace

std::string VideoSettings::validate() const {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    return fmt::format("size {}x{} is outside 16x16..8192x8192", width, height);
  if (static_cast<long long>(width) * height > kMaxVideoPixels)
    return fmt::format(
        "size {}x{} has {} pixels, over the limit of {} (3840x2160; docs/limits.md): a frame "
        "that size needs gigabytes to render and encode",
        width, height, static_cast<long long>(width) * height, kMaxVideoPixels);
  if (width % 2 != 0) return fmt::format("width {} is odd (H.264 needs even sizes)", width);
  if (height % 2 != 0) return fmt::format("height {} is odd (H.264 needs even sizes)", height);
  if (!(fps >= 1.0 && fps <= 240.0)) return fmt::format("frame rate {} is outside 1..240", fps);
  if (crf < 0 || crf > 51) return fmt::format("quality (crf) {} is outside 0..51", crf);
  if (!std::isfinite(audioStartSeconds)) return "the sound track's start time is not a number";
  return {};
}

struct Mp4Writer::State {
  std::filesystem::path out;
  std::filesystem::path temp;
  VideoSettings settings;
  AVFormatContext* format = nullptr;  // owns its AVIOContext once opened
  std::unique_ptr<AVCodecContext, CodecContextDeleter> codec;
  std::unique_ptr<AVFrame, FrameDeleter> frame;
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  std::unique_ptr<SwsContext, ScaleDeleter> scale;
  std::unique_ptr<AudioTrackEncoder> audio;
  AVStream* stream = nullptr;
  int frames = 0;
  bool finished = false;

  [[noreturn]] void fail(const std::string& problem) const {
    throw FileError(out.string(), 0, problem);
  }
  void check(int code, const char* what) const {
    if (code < 0) fail(fmt::format("{}: {}", what, avErrorText(code)));
  }

  // Hands every packet the encoder has ready to the muxer; `frame` null flushes.
  void encode(const AVFrame* input) {
    check(avcodec_send_frame(codec.get(), input), "video encoder refused a frame");
    for (;;) {
      const int got = avcodec_receive_packet(codec.get(), packet.get());
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "video encoder failed");
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet.get()), "cannot write video");
    }
  }

  void close() {
    if (!format) return;
    if (format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    format = nullptr;
  }

  // Also when the constructor throws: nothing half-made is left behind.
  ~State() {
    close();
    if (!finished && !temp.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
    }
  }
};

Mp4Writer::Mp4Writer(std::filesystem::path out, const VideoSettings& settings)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.out = std::move(out);
  s.settings = settings;
  if (const std::string problem = settings.validate(); !problem.empty()) s.fail(problem);
  // Beside OUT, so the final rename stays on one file system; hidden, with our pid.
  const std::filesystem::path folder = s.out.has_parent_path() ? s.out.parent_path() : ".";
  s.temp = folder / fmt::format(".{}.part-{}", s.out.filename().string(), ::getpid());

  // libx264 prints its settings and statistics at the default level; the CLI and the editor
  // report what matters themselves. (FFmpeg's log level is process-wide.)
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (!encoder) {
    s.fail(
        "FFmpeg's libavcodec has no libx264 encoder (install Debian's libavcodec59 "
        "with libx264, as scripts/install-deps.sh does)");
  }
  s.check(avformat_alloc_output_context2(&s.format, nullptr, "mp4", nullptr),
          "cannot set up an MP4 file");
  s.codec.reset(avcodec_alloc_context3(encoder));
  s.frame.reset(av_frame_alloc());
  s.packet.reset(av_packet_alloc());
  if (!s.codec || !s.frame || !s.packet) s.fail("out of memory setting up the encoder");

  const AVRational rate = av_d2q(settings.fps, 1001000);
  AVCodecContext& c = *s.codec;
  c.width = settings.width;
  c.height = settings.height;
  c.time_base = av_inv_q(rate);
  c.framerate = rate;
  c.pix_fmt = AV_PIX_FMT_YUV420P;  // what every player decodes
  c.gop_size =
      std::max(1, static_cast<int>(std::lround(settings.fps * 2)));  // seek points every 2 s
  // Tagged BT.709, limited range: players otherwise guess, and guess differently for HD.
  c.colorspace = AVCOL_SPC_BT709;
  c.color_primaries = AVCOL_PRI_BT709;
  c.color_trc = AVCOL_TRC_BT709;
  c.color_range = AVCOL_RANGE_MPEG;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(c.priv_data, "preset", settings.preset.c_str(), 0);
  av_opt_set(c.priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
  s.check(avcodec_open2(&c, encoder, nullptr), "cannot open the libx264 encoder");

  s.stream = avformat_new_stream(s.format, nullptr);
  if (!s.stream) s.fail("out of memory adding the video stream");
  s.stream->time_base = c.time_base;
  s.stream->avg_frame_rate = rate;
  s.check(avcodec_parameters_from_context(s.stream->codecpar, &c), "cannot describe the video");

  if (!settings.audioFile.empty()) {
    s.audio = std::make_unique<AudioTrackEncoder>(settings.audioFile, settings.audioStartSeconds,
                                                  *s.format);
  }

  s.frame->format = c.pix_fmt;
  s.frame->width = c.width;
  s.frame->height = c.height;
  s.check(av_frame_get_buffer(s.frame.get(), 0), "out of memory for a frame");
  s.scale.reset(sws_getContext(c.width, c.height, AV_PIX_FMT_RGBA, c.width, c.height,
                               AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr));
  if (!s.scale) s.fail("cannot set up the RGBA to YUV conversion");
  // Full-range RGB in, limited-range BT.709 YUV out, matching the stream's tags.
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(s.scale.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);

  const int opened = avio_open(&s.format->pb, s.temp.c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) {
    s.fail(fmt::format("cannot create {} in {}: {}", s.temp.filename().string(), folder.string(),
                       avErrorText(opened)));
  }
  s.check(avformat_write_header(s.format, nullptr), "cannot write the MP4 header");
}

Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::write(const RgbaFrameView& frame) {
  State& s = *state_;
  if (s.finished) s.fail("a frame was written after the video was finished");
  if (!frame.pixels) s.fail("a frame without pixels");
  s.check(av_frame_make_writable(s.frame.get()), "out of memory for a frame");
  const std::uint8_t* source[1] = {frame.pixels};
  const int stride[1] = {static_cast<int>(frame.strideBytes)};
  sws_scale(s.scale.get(), source, stride, 0, s.settings.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames++;
  s.encode(s.frame.get());
  if (s.audio) s.audio->writeUntil(static_cast<double>(s.frames) / s.settings.fps);
}

int Mp4Writer::frameCount() const {
  return state_->frames;
}

void Mp4Writer::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.encode(nullptr);
  if (s.audio) s.audio->writeUntil(static_cast<double>(s.frames) / s.settings.fps, true);
  s.check(av_write_trailer(s.format), "cannot finish the MP4 file");
  const int closed = avio_closep(&s.format->pb);
  if (closed < 0) s.fail("cannot flush the video to disk: " + avErrorText(closed));
  std::error_code ec;
  std::filesystem::rename(s.temp, s.out, ec);
  if (ec) {
    std::filesystem::remove(s.temp, ec);
    s.fail("cannot rename the finished video into place: " + ec.message());
  }
  s.finished = true;
}

const std::filesystem::path& Mp4Writer::path() const {
  return state_->out;
}

std::string Mp4Writer::codecName() const {
  return state_->codec->codec->name;
}

}  // namespace chaoreo
