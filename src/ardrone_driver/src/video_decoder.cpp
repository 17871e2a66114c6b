#include "ardrone_driver/video_decoder.h"

extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <cstring>
#include <stdexcept>

namespace ardrone_driver
{
struct VideoDecoder::Impl
{
  AVCodecContext* ctx = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* sws = nullptr;
  int open_codec = -1;  // PaVE codec id the context was opened for
  bool have_keyframe = false;
  std::vector<uint8_t> padded;

  ~Impl()
  {
    close();
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(sws);
  }

  void close()
  {
    avcodec_free_context(&ctx);
    open_codec = -1;
  }

  bool open(int pave_codec)
  {
    close();
    const AVCodecID id = pave_codec == ardrone_protocol::kPaveCodecMpeg4Avc ? AV_CODEC_ID_H264 : AV_CODEC_ID_MPEG4;
    const AVCodec* codec = avcodec_find_decoder(id);
    if (codec == nullptr)
    {
      return false;
    }
    ctx = avcodec_alloc_context3(codec);
    if (ctx == nullptr)
    {
      return false;
    }
    ctx->flags |= AV_CODEC_FLAG_LOW_DELAY;
    ctx->thread_count = 1;  // frame threading would add one frame of latency per thread
    if (avcodec_open2(ctx, codec, nullptr) < 0)
    {
      close();
      return false;
    }
    open_codec = pave_codec;
    return true;
  }
};

const char* toString(VideoDecodeStatus status)
{
  switch (status)
  {
    case VideoDecodeStatus::kImage:
      return "image";
    case VideoDecodeStatus::kWaitingForKeyframe:
      return "waiting_for_keyframe";
    case VideoDecodeStatus::kNoPicture:
      return "no_picture";
    case VideoDecodeStatus::kAdvertisement:
      return "advertisement";
    case VideoDecodeStatus::kUnsupportedCodec:
      return "unsupported_codec";
    case VideoDecodeStatus::kBadDimensions:
      return "bad_dimensions";
    case VideoDecodeStatus::kDecodeError:
      return "decode_error";
    case VideoDecodeStatus::kCount:
      break;
  }
  return "unknown";
}

bool containsH264Idr(const uint8_t* data, size_t size)
{
  for (size_t i = 0; i + 3 < size; ++i)
  {
    if (data[i] == 0 && data[i + 1] == 0 && data[i + 2] == 1)
    {
      if ((data[i + 3] & 0x1F) == 5)
      {
        return true;
      }
      i += 2;
    }
  }
  return false;
}

VideoDecoder::VideoDecoder() : impl_(new Impl)
{
  // libavcodec reports concealment and bitstream errors on stderr; they are counted here instead.
  av_log_set_level(AV_LOG_QUIET);
  impl_->packet = av_packet_alloc();
  impl_->frame = av_frame_alloc();
  if (impl_->packet == nullptr || impl_->frame == nullptr)
  {
    throw std::runtime_error("VideoDecoder: out of memory allocating libavcodec packet/frame");
  }
}

VideoDecoder::~VideoDecoder() = default;

void VideoDecoder::reset()
{
  impl_->close();
  impl_->have_keyframe = false;
}

VideoDecodeStatus VideoDecoder::decode(const ardrone_protocol::PaveFrame& in, DecodedImage& out)
{
  Impl& d = *impl_;
  const ardrone_protocol::PaveHeader& h = in.header;
  if ((h.control & ardrone_protocol::kPaveControlAdvertisement) != 0)
  {
    return record(VideoDecodeStatus::kAdvertisement);
  }
  if (h.video_codec != ardrone_protocol::kPaveCodecMpeg4Avc && h.video_codec != ardrone_protocol::kPaveCodecMpeg4Visual)
  {
    return record(VideoDecodeStatus::kUnsupportedCodec);
  }
  const bool keyframe =
      h.frame_type == ardrone_protocol::kPaveFrameIdr ||
      (h.video_codec == ardrone_protocol::kPaveCodecMpeg4Visual && h.frame_type == ardrone_protocol::kPaveFrameI) ||
      (h.video_codec == ardrone_protocol::kPaveCodecMpeg4Avc && containsH264Idr(in.payload.data(), in.payload.size()));
  if (d.open_codec != h.video_codec)
  {
    d.have_keyframe = false;
    if (!d.open(h.video_codec))
    {
      return record(VideoDecodeStatus::kUnsupportedCodec);
    }
  }
  if (!d.have_keyframe)
  {
    if (!keyframe)
    {
      return record(VideoDecodeStatus::kWaitingForKeyframe);
    }
    d.have_keyframe = true;
  }
  if (in.payload.empty())
  {
    return record(VideoDecodeStatus::kNoPicture);
  }
  d.padded.assign(in.payload.size() + AV_INPUT_BUFFER_PADDING_SIZE, 0);
  std::memcpy(d.padded.data(), in.payload.data(), in.payload.size());
  d.packet->data = d.padded.data();
  d.packet->size = static_cast<int>(in.payload.size());
  const int sent = avcodec_send_packet(d.ctx, d.packet);
  d.packet->data = nullptr;
  d.packet->size = 0;
  if (sent < 0 && sent != AVERROR(EAGAIN))
  {
    d.have_keyframe = false;
    return record(VideoDecodeStatus::kDecodeError);
  }
  // With low delay and no B-frames every packet yields its picture at once; if several are
  // queued, each is converted and the newest one wins.
  VideoDecodeStatus status = VideoDecodeStatus::kNoPicture;
  while (true)
  {
    const int r = avcodec_receive_frame(d.ctx, d.frame);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
    {
      break;
    }
    if (r < 0)
    {
      d.have_keyframe = false;
      return record(VideoDecodeStatus::kDecodeError);
    }
    status = convert(h, in.arrival_s, out);
    if (status != VideoDecodeStatus::kImage)
    {
      break;
    }
  }
  return record(status);
}

VideoDecodeStatus VideoDecoder::convert(const ardrone_protocol::PaveHeader& h, double arrival_s, DecodedImage& out)
{
  Impl& d = *impl_;
  const int width = h.display_width != 0 ? h.display_width : d.frame->width;
  const int height = h.display_height != 0 ? h.display_height : d.frame->height;
  if (width <= 0 || height <= 0 || width > d.frame->width || height > d.frame->height)
  {
    return VideoDecodeStatus::kBadDimensions;
  }
  d.sws = sws_getCachedContext(d.sws, width, height, static_cast<AVPixelFormat>(d.frame->format), width, height,
                               AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (d.sws == nullptr)
  {
    return VideoDecodeStatus::kDecodeError;
  }
  out.width = static_cast<uint32_t>(width);
  out.height = static_cast<uint32_t>(height);
  out.rgb.resize(static_cast<size_t>(width) * height * 3);
  uint8_t* dst[4] = {out.rgb.data(), nullptr, nullptr, nullptr};
  int dst_stride[4] = {width * 3, 0, 0, 0};
  // Only the first `height` rows: the crop from the macroblock-aligned 368 to the 360 displayed.
  sws_scale(d.sws, d.frame->data, d.frame->linesize, 0, height, dst, dst_stride);
  out.frame_number = h.frame_number;
  out.timestamp_ms = h.timestamp_ms;
  out.arrival_s = arrival_s;
  return VideoDecodeStatus::kImage;
}

}  // namespace ardrone_driver
