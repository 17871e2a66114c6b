#include <gtest/gtest.h>

extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
namespace
{
std::vector<uint8_t> readFile(const std::string& name)
{
  std::ifstream in(std::string(ARDRONE_DRIVER_TEST_DATA) + "/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << "missing test data " << name;
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<ardrone_protocol::PaveFrame> parseAll(const std::vector<uint8_t>& d, size_t chunk,
                                                  ardrone_protocol::PaveParser& parser)
{
  std::vector<ardrone_protocol::PaveFrame> frames;
  for (size_t i = 0; i < d.size(); i += chunk)
  {
    parser.feed(d.data() + i, std::min(chunk, d.size() - i));
    ardrone_protocol::PaveFrame f;
    while (parser.next(f))
    {
      frames.push_back(f);
    }
  }
  return frames;
}

double meanAbsDiff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
  }
  return sum / static_cast<double>(a.size());
}

double stddev(const std::vector<uint8_t>& a)
{
  double mean = 0.0;
  for (uint8_t v : a)
  {
    mean += v;
  }
  mean /= static_cast<double>(a.size());
  double var = 0.0;
  for (uint8_t v : a)
  {
    var += (v - mean) * (v - mean);
  }
  return std::sqrt(var / static_cast<double>(a.size()));
}

TEST(Pave, CaptureHasTwentyFramesAtAnyChunking)
{
  const std::vector<uint8_t> d = readFile("pave.bin");
  for (size_t chunk : {size_t{1}, size_t{7}, size_t{1000}, size_t{1460}, d.size()})
  {
    ardrone_protocol::PaveParser parser;
    const std::vector<ardrone_protocol::PaveFrame> frames = parseAll(d, chunk, parser);
    ASSERT_EQ(frames.size(), 20u) << "chunk " << chunk;
    EXPECT_EQ(parser.framesParsed(), 20u);
    EXPECT_EQ(parser.bufferedBytes(), 0u);
    for (int e = 0; e < static_cast<int>(ardrone_protocol::PaveError::kCount); ++e)
    {
      EXPECT_EQ(parser.errorCount(static_cast<ardrone_protocol::PaveError>(e)), 0u)
          << toString(static_cast<ardrone_protocol::PaveError>(e));
    }
    const ardrone_protocol::PaveHeader& h0 = frames[0].header;
    EXPECT_EQ(h0.version, 2);
    EXPECT_EQ(h0.video_codec, ardrone_protocol::kPaveCodecMpeg4Avc);
    EXPECT_EQ(h0.header_size, 64);
    EXPECT_EQ(h0.payload_size, 2632u);
    EXPECT_EQ(h0.encoded_width, 640);
    EXPECT_EQ(h0.encoded_height, 368);
    EXPECT_EQ(h0.display_width, 640);
    EXPECT_EQ(h0.display_height, 360);
    EXPECT_EQ(h0.frame_number, 17368u);
    EXPECT_EQ(h0.timestamp_ms, 1792570814u);
    EXPECT_EQ(h0.frame_type, ardrone_protocol::kPaveFrameP);
    EXPECT_EQ(h0.stream_id, 5);
    EXPECT_EQ(frames[0].payload.size(), 2632u);
    // Frames 3 and 18 are the IDRs, with SPS (14 bytes) and PPS (10 bytes).
    for (size_t i = 0; i < frames.size(); ++i)
    {
      const bool idr = i == 3 || i == 18;
      EXPECT_EQ(frames[i].header.frame_type, idr ? ardrone_protocol::kPaveFrameIdr : ardrone_protocol::kPaveFrameP)
          << i;
      EXPECT_EQ(containsH264Idr(frames[i].payload.data(), frames[i].payload.size()), idr) << i;
    }
    EXPECT_EQ(frames[3].header.header1_size, 14);
    EXPECT_EQ(frames[3].header.header2_size, 10);
    EXPECT_EQ(frames[3].header.payload_size, 18800u);
    EXPECT_EQ(frames[3].header.frame_number, 17565u);
    EXPECT_EQ(frames[19].header.frame_number, 17581u);
  }
}

TEST(Pave, SixtyEightByteHeaders)
{
  const std::vector<uint8_t> d = readFile("pave-68.bin");
  ardrone_protocol::PaveParser parser;
  const std::vector<ardrone_protocol::PaveFrame> frames = parseAll(d, 333, parser);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(parser.errorCount(ardrone_protocol::PaveError::kGarbageBytes), 0u);
  for (const ardrone_protocol::PaveFrame& f : frames)
  {
    EXPECT_EQ(f.header.header_size, 68);
    EXPECT_EQ(f.header.extra.size(), 4u);
    // The payload starts right after the 68 bytes: an Annex-B start code.
    ASSERT_GE(f.payload.size(), 4u);
    EXPECT_EQ(f.payload[2], 0x00);
    EXPECT_EQ(f.payload[3], 0x01);
  }
  EXPECT_EQ(frames[0].header.frame_type, ardrone_protocol::kPaveFrameIdr);
  EXPECT_EQ(frames[0].header.payload_size, 10180u);
  EXPECT_EQ(frames[0].header.frame_number, 245401u);
  EXPECT_EQ(frames[4].header.frame_number, 245405u);
  // Re-encoding reproduces the capture byte for byte, extra header bytes included.
  std::vector<uint8_t> again;
  for (const ardrone_protocol::PaveFrame& f : frames)
  {
    const std::vector<uint8_t> e = ardrone_protocol::encodePaveFrame(f.header, f.payload.data(), f.payload.size());
    again.insert(again.end(), e.begin(), e.end());
  }
  EXPECT_EQ(again, d);
}

TEST(Pave, ResynchronisesAfterGarbageAndRefusesOversizedPayloads)
{
  const std::vector<uint8_t> d = readFile("pave.bin");
  ardrone_protocol::PaveParser reference;
  const std::vector<ardrone_protocol::PaveFrame> good = parseAll(d, d.size(), reference);
  ASSERT_EQ(good.size(), 20u);

  std::vector<uint8_t> stream(1000, 0xAA);  // garbage before the first frame
  size_t garbage = 1000;
  for (size_t i = 0; i < good.size(); ++i)
  {
    std::vector<uint8_t> e =
        ardrone_protocol::encodePaveFrame(good[i].header, good[i].payload.data(), good[i].payload.size());
    if (i == 5)
    {
      // A header claiming a 10 MB payload: refused, the parser resyncs on the next signature.
      std::vector<uint8_t> bogus = e;
      bogus[8] = 0x00;
      bogus[9] = 0x00;
      bogus[10] = 0xA0;
      bogus[11] = 0x00;
      stream.insert(stream.end(), bogus.begin(), bogus.begin() + 200);
      garbage += 200 - 1;  // all but the refused signature's first byte are skipped as garbage
    }
    if (i == 9)
    {
      // A header with an impossible header_size of 20 bytes.
      std::vector<uint8_t> bogus = e;
      bogus[6] = 20;
      bogus[7] = 0;
      stream.insert(stream.end(), bogus.begin(), bogus.begin() + 100);
      garbage += 100 - 1;
    }
    if (i == 12)
    {
      const std::vector<uint8_t> noise = {'P', 'a', 'V', 0x00, 'P', 'a', 0x13, 0x37};
      stream.insert(stream.end(), noise.begin(), noise.end());
      garbage += noise.size();
    }
    stream.insert(stream.end(), e.begin(), e.end());
  }
  for (size_t chunk : {size_t{3}, size_t{512}, stream.size()})
  {
    ardrone_protocol::PaveParser parser;
    const std::vector<ardrone_protocol::PaveFrame> frames = parseAll(stream, chunk, parser);
    ASSERT_EQ(frames.size(), 20u) << "chunk " << chunk;
    for (size_t i = 0; i < frames.size(); ++i)
    {
      EXPECT_EQ(frames[i].payload, good[i].payload) << i;
      EXPECT_EQ(frames[i].header.frame_number, good[i].header.frame_number) << i;
    }
    EXPECT_EQ(parser.errorCount(ardrone_protocol::PaveError::kOversizedPayload), 1u);
    EXPECT_EQ(parser.errorCount(ardrone_protocol::PaveError::kBadHeaderSize), 1u);
    EXPECT_EQ(parser.errorCount(ardrone_protocol::PaveError::kGarbageBytes), garbage);
  }
}

TEST(Pave, MemoryStaysBoundedOnEndlessGarbage)
{
  ardrone_protocol::PaveParser::Params params;
  params.max_payload_bytes = 4096;
  ardrone_protocol::PaveParser parser(params);
  const std::vector<uint8_t> junk(100000, 0x11);
  ardrone_protocol::PaveFrame f;
  for (int i = 0; i < 50; ++i)
  {
    parser.feed(junk.data(), junk.size());
    EXPECT_FALSE(parser.next(f));
    EXPECT_LE(parser.bufferedBytes(), 3u);
  }
  EXPECT_EQ(parser.errorCount(ardrone_protocol::PaveError::kGarbageBytes), 50u * 100000 - 3);
  params.max_payload_bytes = 10;
  EXPECT_THROW(ardrone_protocol::PaveParser{params}, std::invalid_argument);
}

TEST(Pave, TruncatedFrameIsHeldUntilComplete)
{
  const std::vector<uint8_t> d = readFile("pave-68.bin");
  ardrone_protocol::PaveParser parser;
  parser.feed(d.data(), 5000);  // the first frame is 68 + 10180 bytes
  ardrone_protocol::PaveFrame f;
  EXPECT_FALSE(parser.next(f));
  EXPECT_EQ(parser.bufferedBytes(), 5000u);
  parser.feed(d.data() + 5000, 68 + 10180 - 5000, 12.5);
  ASSERT_TRUE(parser.next(f));
  EXPECT_EQ(f.payload.size(), 10180u);
  EXPECT_DOUBLE_EQ(f.arrival_s, 12.5);
  parser.reset();
  EXPECT_EQ(parser.bufferedBytes(), 0u);
}

TEST(Video, CaptureDecodesSeventeenImagesAfterTheIdr)
{
  const std::vector<uint8_t> d = readFile("pave.bin");
  ardrone_protocol::PaveParser parser;
  const std::vector<ardrone_protocol::PaveFrame> frames = parseAll(d, 4096, parser);
  ASSERT_EQ(frames.size(), 20u);
  VideoDecoder decoder;
  std::vector<DecodedImage> images;
  std::vector<VideoDecodeStatus> status;
  for (const ardrone_protocol::PaveFrame& f : frames)
  {
    DecodedImage img;
    status.push_back(decoder.decode(f, img));
    if (status.back() == VideoDecodeStatus::kImage)
    {
      images.push_back(img);
    }
  }
  // The three P-frames before the first IDR are dropped, not shown as garbage.
  EXPECT_EQ(status[0], VideoDecodeStatus::kWaitingForKeyframe);
  EXPECT_EQ(status[1], VideoDecodeStatus::kWaitingForKeyframe);
  EXPECT_EQ(status[2], VideoDecodeStatus::kWaitingForKeyframe);
  ASSERT_EQ(images.size(), 17u);
  EXPECT_EQ(decoder.count(VideoDecodeStatus::kImage), 17u);
  EXPECT_EQ(decoder.count(VideoDecodeStatus::kWaitingForKeyframe), 3u);
  EXPECT_EQ(decoder.count(VideoDecodeStatus::kDecodeError), 0u);
  EXPECT_EQ(images[0].frame_number, 17565u);
  for (size_t i = 0; i < images.size(); ++i)
  {
    EXPECT_EQ(images[i].width, 640u);
    EXPECT_EQ(images[i].height, 360u);  // cropped from the 368 rows encoded
    ASSERT_EQ(images[i].rgb.size(), 640u * 360 * 3);
    EXPECT_GT(stddev(images[i].rgb), 10.0) << "image " << i << " is flat";
    if (i > 0)
    {
      // Consecutive frames of a 30 fps stream differ little; garbage would not.
      EXPECT_LT(meanAbsDiff(images[i].rgb, images[i - 1].rgb), 20.0) << i;
    }
  }
  // After a reset (reconnect), P-frames are dropped again until the next IDR.
  decoder.reset();
  DecodedImage img;
  EXPECT_EQ(decoder.decode(frames[4], img), VideoDecodeStatus::kWaitingForKeyframe);
  EXPECT_EQ(decoder.decode(frames[18], img), VideoDecodeStatus::kImage);
}

TEST(Video, SixtyEightByteStreamDecodes)
{
  const std::vector<uint8_t> d = readFile("pave-68.bin");
  ardrone_protocol::PaveParser parser;
  const std::vector<ardrone_protocol::PaveFrame> frames = parseAll(d, d.size(), parser);
  VideoDecoder decoder;
  int n = 0;
  for (const ardrone_protocol::PaveFrame& f : frames)
  {
    DecodedImage img;
    if (decoder.decode(f, img) == VideoDecodeStatus::kImage)
    {
      ++n;
      EXPECT_EQ(img.width, 640u);
      EXPECT_EQ(img.height, 360u);
    }
  }
  EXPECT_EQ(n, 5);
}

TEST(Video, RefusesWhatItCannotShow)
{
  VideoDecoder decoder;
  DecodedImage img;
  ardrone_protocol::PaveFrame f;
  f.header.video_codec = ardrone_protocol::kPaveCodecP264;  // AR.Drone 1.0 codec
  f.header.frame_type = ardrone_protocol::kPaveFrameIdr;
  f.payload.assign(100, 0);
  EXPECT_EQ(decoder.decode(f, img), VideoDecodeStatus::kUnsupportedCodec);
  f.header.video_codec = ardrone_protocol::kPaveCodecMpeg4Avc;
  f.header.control = ardrone_protocol::kPaveControlAdvertisement;
  EXPECT_EQ(decoder.decode(f, img), VideoDecodeStatus::kAdvertisement);
  EXPECT_EQ(decoder.count(VideoDecodeStatus::kUnsupportedCodec), 1u);
  EXPECT_EQ(decoder.count(VideoDecodeStatus::kAdvertisement), 1u);
  EXPECT_EQ(img.rgb.size(), 0u);
}

// Synthetic ground truth: a smooth RGB pattern (with 8 magenta rows below the 360 displayed),
// encoded with libavcodec, framed in PaVE, decoded by VideoDecoder, compared pixel by pixel.
class SyntheticStream : public ::testing::TestWithParam<int>
{
};

uint8_t patternValue(int x, int y, int c, int t)
{
  if (y >= 360)
  {
    return c == 1 ? 0 : 255;  // magenta: must be cropped away
  }
  const double v = 128.0 + 90.0 * std::sin(0.02 * x + 0.7 * c + 0.1 * t) * std::cos(0.015 * y - 0.3 * c);
  return static_cast<uint8_t>(std::lround(v));
}

TEST_P(SyntheticStream, DecodesToTheEncodedPicture)
{
  const int pave_codec = GetParam();
  const AVCodec* codec = pave_codec == ardrone_protocol::kPaveCodecMpeg4Avc ? avcodec_find_encoder_by_name("libx264")
                                                                            : avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  ASSERT_NE(codec, nullptr);
  AVCodecContext* enc = avcodec_alloc_context3(codec);
  enc->width = 640;
  enc->height = 368;
  enc->pix_fmt = AV_PIX_FMT_YUV420P;
  enc->time_base = AVRational{1, 30};
  enc->gop_size = 5;
  enc->max_b_frames = 0;
  if (pave_codec == ardrone_protocol::kPaveCodecMpeg4Avc)
  {
    av_opt_set(enc->priv_data, "preset", "ultrafast", 0);
    av_opt_set(enc->priv_data, "tune", "zerolatency", 0);
    av_opt_set(enc->priv_data, "crf", "12", 0);
  }
  else
  {
    enc->flags |= AV_CODEC_FLAG_QSCALE;
    enc->global_quality = FF_QP2LAMBDA * 2;
  }
  ASSERT_EQ(avcodec_open2(enc, codec, nullptr), 0);
  AVFrame* yuv = av_frame_alloc();
  yuv->format = enc->pix_fmt;
  yuv->width = 640;
  yuv->height = 368;
  ASSERT_EQ(av_frame_get_buffer(yuv, 0), 0);
  AVPacket* pkt = av_packet_alloc();

  VideoDecoder decoder;
  int images = 0;
  for (int t = 0; t < 8; ++t)
  {
    ASSERT_EQ(av_frame_make_writable(yuv), 0);
    // BT.601 limited range, the conversion swscale inverts by default.
    for (int y = 0; y < 368; ++y)
    {
      for (int x = 0; x < 640; ++x)
      {
        const double r = patternValue(x, y, 0, t);
        const double g = patternValue(x, y, 1, t);
        const double b = patternValue(x, y, 2, t);
        yuv->data[0][y * yuv->linesize[0] + x] =
            static_cast<uint8_t>(std::lround(16 + 0.257 * r + 0.504 * g + 0.098 * b));
        if (x % 2 == 0 && y % 2 == 0)
        {
          yuv->data[1][(y / 2) * yuv->linesize[1] + x / 2] =
              static_cast<uint8_t>(std::lround(128 - 0.148 * r - 0.291 * g + 0.439 * b));
          yuv->data[2][(y / 2) * yuv->linesize[2] + x / 2] =
              static_cast<uint8_t>(std::lround(128 + 0.439 * r - 0.368 * g - 0.071 * b));
        }
      }
    }
    yuv->pts = t;
    ASSERT_EQ(avcodec_send_frame(enc, yuv), 0);
    while (avcodec_receive_packet(enc, pkt) == 0)
    {
      ardrone_protocol::PaveFrame f;
      f.header.video_codec = static_cast<uint8_t>(pave_codec);
      f.header.encoded_width = 640;
      f.header.encoded_height = 368;
      f.header.display_width = 640;
      f.header.display_height = 360;
      f.header.frame_number = static_cast<uint32_t>(t);
      f.header.frame_type =
          (pkt->flags & AV_PKT_FLAG_KEY) ? ardrone_protocol::kPaveFrameIdr : ardrone_protocol::kPaveFrameP;
      f.payload.assign(pkt->data, pkt->data + pkt->size);
      av_packet_unref(pkt);
      // Through the wire format and the parser, as the driver receives it.
      const std::vector<uint8_t> wire = ardrone_protocol::encodePaveFrame(f.header, f.payload.data(), f.payload.size());
      ardrone_protocol::PaveParser parser;
      parser.feed(wire.data(), wire.size());
      ardrone_protocol::PaveFrame g;
      ASSERT_TRUE(parser.next(g));
      DecodedImage img;
      ASSERT_EQ(decoder.decode(g, img), VideoDecodeStatus::kImage) << "frame " << t;
      ASSERT_EQ(img.width, 640u);
      ASSERT_EQ(img.height, 360u);
      double err = 0.0;
      int max_err = 0;
      for (int y = 0; y < 360; ++y)
      {
        for (int x = 0; x < 640; ++x)
        {
          for (int c = 0; c < 3; ++c)
          {
            const int e = std::abs(img.rgb[(y * 640 + x) * 3 + c] - patternValue(x, y, c, t));
            err += e;
            max_err = std::max(max_err, e);
          }
        }
      }
      // Smooth content survives 4:2:0 and a high-quality encode within a few grey levels; the
      // magenta rows below 360 would add errors of 100+ if the crop were wrong.
      EXPECT_LT(err / (640.0 * 360 * 3), 3.0) << "frame " << t;
      EXPECT_LT(max_err, 40) << "frame " << t;
      ++images;
    }
  }
  EXPECT_EQ(images, 8);
  av_packet_free(&pkt);
  av_frame_free(&yuv);
  avcodec_free_context(&enc);
}

INSTANTIATE_TEST_SUITE_P(Codecs, SyntheticStream,
                         ::testing::Values(static_cast<int>(ardrone_protocol::kPaveCodecMpeg4Avc),
                                           static_cast<int>(ardrone_protocol::kPaveCodecMpeg4Visual)));

}  // namespace
}  // namespace ardrone_driver
