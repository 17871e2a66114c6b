#include "ardrone_emulator/video_stream.h"

extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "ardrone_protocol/pave.h"

namespace ardrone_emulator
{
namespace
{
constexpr int kMinBitrateKbps = 100;
constexpr int kMaxBitrateKbps = 20000;
constexpr uint8_t kNalSei = 6;
constexpr uint8_t kNalSps = 7;
constexpr uint8_t kNalPps = 8;
constexpr uint8_t kNalIdr = 5;
constexpr uint16_t kStreamIdH264_360p = 1;

struct Nal
{
  const uint8_t* data;  // after the start code
  size_t size;
  uint8_t type;
};

// Splits an Annex-B buffer at its start codes (00 00 01 or 00 00 00 01).
std::vector<Nal> splitNals(const uint8_t* data, size_t size)
{
  std::vector<size_t> starts;  // first payload byte of each NAL
  std::vector<size_t> code_begin;
  for (size_t i = 0; i + 2 < size; ++i)
  {
    if (data[i] == 0 && data[i + 1] == 0 && data[i + 2] == 1)
    {
      code_begin.push_back(i > 0 && data[i - 1] == 0 ? i - 1 : i);
      starts.push_back(i + 3);
      i += 2;
    }
  }
  std::vector<Nal> nals;
  for (size_t k = 0; k < starts.size(); ++k)
  {
    const size_t end = k + 1 < starts.size() ? code_begin[k + 1] : size;
    if (end > starts[k])
    {
      nals.push_back(Nal{data + starts[k], end - starts[k], static_cast<uint8_t>(data[starts[k]] & 0x1F)});
    }
  }
  return nals;
}

void appendNal(const Nal& nal, std::vector<uint8_t>* out)
{
  static const uint8_t kStartCode[4] = {0, 0, 0, 1};
  out->insert(out->end(), kStartCode, kStartCode + 4);
  out->insert(out->end(), nal.data, nal.data + nal.size);
}

std::string number(double v)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(10) << v;
  return os.str();
}

std::string avError(int code)
{
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof(text));
  return text;
}
}  // namespace

StreamMapping streamMapping(int width_px, int height_px)
{
  if (width_px <= 0 || height_px <= 0)
  {
    throw std::invalid_argument("streamMapping: camera size " + std::to_string(width_px) + "x" +
                                std::to_string(height_px) + " must be positive");
  }
  StreamMapping m;
  m.scale_x = static_cast<double>(kStreamWidthPx) / width_px;
  m.scaled_height_px = std::max(1, static_cast<int>(std::lround(height_px * m.scale_x)));
  m.scale_y = static_cast<double>(m.scaled_height_px) / height_px;
  // Floor division also for the padding case (negative), so that the picture stays centred.
  const int excess = m.scaled_height_px - kStreamHeightPx;
  m.crop_rows = excess >= 0 ? excess / 2 : -((-excess + 1) / 2);
  return m;
}

void toStreamImage(const cv::Mat& image, cv::Mat* stream_image)
{
  if (image.empty() || image.type() != CV_8UC3)
  {
    throw std::invalid_argument("toStreamImage: expected a non-empty CV_8UC3 image");
  }
  if (image.cols == kStreamWidthPx && image.rows == kStreamHeightPx)
  {
    image.copyTo(*stream_image);
    return;
  }
  const StreamMapping m = streamMapping(image.cols, image.rows);
  cv::Mat scaled;
  cv::resize(image, scaled, cv::Size(kStreamWidthPx, m.scaled_height_px), 0.0, 0.0, cv::INTER_LINEAR);
  if (m.crop_rows >= 0)
  {
    scaled(cv::Rect(0, m.crop_rows, kStreamWidthPx, kStreamHeightPx)).copyTo(*stream_image);
    return;
  }
  stream_image->create(kStreamHeightPx, kStreamWidthPx, CV_8UC3);
  stream_image->setTo(cv::Scalar::all(0));
  scaled.copyTo((*stream_image)(cv::Rect(0, -m.crop_rows, kStreamWidthPx, m.scaled_height_px)));
}

visual_map::CameraIntrinsics streamIntrinsics(const visual_map::CameraIntrinsics& camera)
{
  const StreamMapping m = streamMapping(camera.width_px, camera.height_px);
  visual_map::CameraIntrinsics s = camera;
  s.fx = m.scale_x * camera.fx;
  s.fy = m.scale_y * camera.fy;
  s.cx = m.u(camera.cx);
  s.cy = m.v(camera.cy);
  s.width_px = kStreamWidthPx;
  s.height_px = kStreamHeightPx;
  return s;
}

std::string compareIntrinsics(const visual_map::CameraIntrinsics& expected, const visual_map::CameraIntrinsics& actual,
                              double tolerance_px)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  if (expected.width_px != actual.width_px || expected.height_px != actual.height_px)
  {
    os << "size " << expected.width_px << "x" << expected.height_px << " instead of " << actual.width_px << "x"
       << actual.height_px;
    return os.str();
  }
  const double e[4] = {expected.fx, expected.fy, expected.cx, expected.cy};
  const double a[4] = {actual.fx, actual.fy, actual.cx, actual.cy};
  const char* names[4] = {"fx", "fy", "cx", "cy"};
  for (int i = 0; i < 4; ++i)
  {
    if (!(std::abs(e[i] - a[i]) <= tolerance_px))
    {
      os << names[i] << " " << e[i] << " instead of " << a[i] << " px";
      return os.str();
    }
  }
  for (size_t i = 0; i < expected.distortion.size(); ++i)
  {
    if (!(std::abs(expected.distortion[i] - actual.distortion[i]) <= 1e-6))
    {
      os << "distortion coefficient " << i << " " << expected.distortion[i] << " instead of " << actual.distortion[i];
      return os.str();
    }
  }
  return "";
}

std::string cameraInfoYaml(const visual_map::CameraIntrinsics& in, const std::string& camera_name)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  const std::string fx = number(in.fx), fy = number(in.fy), cx = number(in.cx), cy = number(in.cy);
  os << "image_width: " << in.width_px << "\n"
     << "image_height: " << in.height_px << "\n"
     << "camera_name: " << camera_name << "\n"
     << "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [" << fx << ", 0.0, " << cx << ", 0.0, " << fy << ", " << cy
     << ", 0.0, 0.0, 1.0]\n"
     << "distortion_model: plumb_bob\n"
     << "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [";
  for (size_t i = 0; i < in.distortion.size(); ++i)
  {
    os << (i ? ", " : "") << number(in.distortion[i]);
  }
  os << "]\n"
     << "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]\n"
     << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [" << fx << ", 0.0, " << cx << ", 0.0, 0.0, " << fy << ", "
     << cy << ", 0.0, 0.0, 0.0, 1.0, 0.0]\n";
  return os.str();
}

struct H264Encoder::Impl
{
  AVCodecContext* ctx = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  cv::Mat padded;

  ~Impl()
  {
    avcodec_free_context(&ctx);
    av_frame_free(&frame);
    av_packet_free(&packet);
    sws_freeContext(sws);
  }
};

void H264Encoder::Params::validate() const
{
  if (fps < 1 || fps > 60)
  {
    throw std::invalid_argument("H264Encoder: fps = " + std::to_string(fps) + " (must be in [1, 60])");
  }
  if (gop_frames < 1 || gop_frames > 300)
  {
    throw std::invalid_argument("H264Encoder: gop_frames = " + std::to_string(gop_frames) + " (must be in [1, 300])");
  }
  if (bitrate_kbps < kMinBitrateKbps || bitrate_kbps > kMaxBitrateKbps)
  {
    throw std::invalid_argument("H264Encoder: bitrate_kbps = " + std::to_string(bitrate_kbps) +
                                " (must be in [100, 20000])");
  }
}

H264Encoder::H264Encoder(const Params& params) : impl_(new Impl), params_(params)
{
  params_.validate();
  // libx264 logs its settings on every open; keep libavcodec to errors (the driver's decoder even
  // silences it).
  if (av_log_get_level() > AV_LOG_ERROR)
  {
    av_log_set_level(AV_LOG_ERROR);
  }
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr)
  {
    throw std::runtime_error("H264Encoder: libavcodec has no libx264 encoder (install libavcodec with libx264)");
  }
  Impl& d = *impl_;
  d.ctx = avcodec_alloc_context3(codec);
  d.frame = av_frame_alloc();
  d.packet = av_packet_alloc();
  if (d.ctx == nullptr || d.frame == nullptr || d.packet == nullptr)
  {
    throw std::runtime_error("H264Encoder: out of memory allocating the libavcodec context");
  }
  d.ctx->width = kStreamWidthPx;
  d.ctx->height = kStreamEncodedHeightPx;
  d.ctx->pix_fmt = AV_PIX_FMT_YUV420P;
  d.ctx->time_base = AVRational{1, params_.fps};
  d.ctx->framerate = AVRational{params_.fps, 1};
  d.ctx->gop_size = params_.gop_frames;
  d.ctx->max_b_frames = 0;
  d.ctx->bit_rate = static_cast<int64_t>(params_.bitrate_kbps) * 1000;
  d.ctx->rc_max_rate = d.ctx->bit_rate;
  d.ctx->rc_buffer_size = static_cast<int>(d.ctx->bit_rate);  // one second of VBV buffer
  d.ctx->thread_count = 1;
  av_opt_set(d.ctx->priv_data, "preset", "ultrafast", 0);
  av_opt_set(d.ctx->priv_data, "tune", "zerolatency", 0);
  av_opt_set(d.ctx->priv_data, "profile", "baseline", 0);
  // A forced keyframe must be an IDR (a new client decodes from it), not a plain I frame.
  av_opt_set(d.ctx->priv_data, "forced-idr", "1", 0);
  const int opened = avcodec_open2(d.ctx, codec, nullptr);
  if (opened < 0)
  {
    throw std::runtime_error("H264Encoder: libx264 refused the settings: " + avError(opened));
  }
  d.frame->format = AV_PIX_FMT_YUV420P;
  d.frame->width = kStreamWidthPx;
  d.frame->height = kStreamEncodedHeightPx;
  if (av_frame_get_buffer(d.frame, 0) < 0)
  {
    throw std::runtime_error("H264Encoder: cannot allocate the picture buffer");
  }
  d.sws = sws_getContext(kStreamWidthPx, kStreamEncodedHeightPx, AV_PIX_FMT_RGB24, kStreamWidthPx,
                         kStreamEncodedHeightPx, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (d.sws == nullptr)
  {
    throw std::runtime_error("H264Encoder: cannot create the RGB -> YUV420P converter");
  }
}

H264Encoder::~H264Encoder() = default;

void H264Encoder::setBitrate(int bitrate_kbps)
{
  const int kbps = std::clamp(bitrate_kbps, kMinBitrateKbps, kMaxBitrateKbps);
  params_.bitrate_kbps = kbps;
  // libavcodec's libx264 wrapper reconfigures x264 when it sees the new rates on the next frame.
  impl_->ctx->bit_rate = static_cast<int64_t>(kbps) * 1000;
  impl_->ctx->rc_max_rate = impl_->ctx->bit_rate;
}

bool H264Encoder::encode(const cv::Mat& rgb, bool force_idr, EncodedFrame* out)
{
  if (rgb.type() != CV_8UC3 || rgb.cols != kStreamWidthPx || rgb.rows != kStreamHeightPx)
  {
    return false;
  }
  Impl& d = *impl_;
  cv::copyMakeBorder(rgb, d.padded, 0, kStreamEncodedHeightPx - kStreamHeightPx, 0, 0, cv::BORDER_REPLICATE);
  if (av_frame_make_writable(d.frame) < 0)
  {
    return false;
  }
  const uint8_t* src[4] = {d.padded.data, nullptr, nullptr, nullptr};
  const int src_stride[4] = {static_cast<int>(d.padded.step[0]), 0, 0, 0};
  sws_scale(d.sws, src, src_stride, 0, kStreamEncodedHeightPx, d.frame->data, d.frame->linesize);
  d.frame->pts = static_cast<int64_t>(frames_);
  d.frame->pict_type = force_idr ? AV_PICTURE_TYPE_I : AV_PICTURE_TYPE_NONE;
  if (avcodec_send_frame(d.ctx, d.frame) < 0)
  {
    return false;
  }
  ++frames_;
  std::vector<uint8_t> bitstream;
  while (true)
  {
    const int r = avcodec_receive_packet(d.ctx, d.packet);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
    {
      break;
    }
    if (r < 0)
    {
      return false;
    }
    bitstream.insert(bitstream.end(), d.packet->data, d.packet->data + d.packet->size);
    av_packet_unref(d.packet);
  }
  if (bitstream.empty())
  {
    return false;  // zerolatency never holds a frame back; nothing came out: treat as a failure
  }
  // Reorder as the drone sends it: SPS, PPS, then the slices; x264's SEI (encoder version
  // string) is dropped.
  EncodedFrame f;
  const std::vector<Nal> nals = splitNals(bitstream.data(), bitstream.size());
  for (uint8_t wanted : {kNalSps, kNalPps})
  {
    for (const Nal& n : nals)
    {
      if (n.type == wanted)
      {
        appendNal(n, &f.annexb);
        (wanted == kNalSps ? f.sps_bytes : f.pps_bytes) = static_cast<uint8_t>(std::min<size_t>(n.size + 4, 255));
        break;
      }
    }
  }
  for (const Nal& n : nals)
  {
    if (n.type == kNalSps || n.type == kNalPps || n.type == kNalSei)
    {
      continue;
    }
    f.idr = f.idr || n.type == kNalIdr;
    appendNal(n, &f.annexb);
  }
  *out = std::move(f);
  return true;
}

std::vector<uint8_t> paveFrame(const EncodedFrame& frame, uint32_t frame_number, uint32_t timestamp_ms,
                               uint64_t stream_byte_position)
{
  ardrone_protocol::PaveHeader h;
  h.version = 2;
  h.video_codec = ardrone_protocol::kPaveCodecMpeg4Avc;
  h.header_size = 64;
  h.encoded_width = kStreamWidthPx;
  h.encoded_height = kStreamEncodedHeightPx;
  h.display_width = kStreamWidthPx;
  h.display_height = kStreamHeightPx;
  h.frame_number = frame_number;
  h.timestamp_ms = timestamp_ms;
  h.total_chunks = 1;
  h.chunk_index = 0;
  h.frame_type = frame.idr ? ardrone_protocol::kPaveFrameIdr : ardrone_protocol::kPaveFrameP;
  h.control = 0;
  h.stream_byte_position_lw = static_cast<uint32_t>(stream_byte_position & 0xFFFFFFFFu);
  h.stream_byte_position_uw = static_cast<uint32_t>(stream_byte_position >> 32);
  h.stream_id = kStreamIdH264_360p;
  h.total_slices = 1;
  h.slice_index = 0;
  h.header1_size = frame.sps_bytes;
  h.header2_size = frame.pps_bytes;
  return ardrone_protocol::encodePaveFrame(h, frame.annexb.data(), frame.annexb.size());
}

}  // namespace ardrone_emulator
