#ifndef ARDRONE_DRIVER_VIDEO_DECODER_H
#define ARDRONE_DRIVER_VIDEO_DECODER_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
// One decoded picture, rgb8, cropped to the PaVE display size, rows packed (step = 3 * width).
struct DecodedImage
{
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgb;
  uint32_t frame_number = 0;  // PaVE frame number
  uint32_t timestamp_ms = 0;  // PaVE timestamp (drone clock)
  double arrival_s = 0.0;     // caller's clock when the frame's last byte arrived
  // An AR.Drone 1.0 view: the video channel and the size of the UVLC picture this image was cut
  // from (its camera_info is the view's, not the full camera's); -1 = a whole picture (2.0).
  int view_channel = -1;
  uint32_t picture_width = 0;
  uint32_t picture_height = 0;
};

// Outcome of feeding one PaVE frame to the decoder.
enum class VideoDecodeStatus : int
{
  kImage = 0,           // `out` holds a new picture
  kWaitingForKeyframe,  // frame before the first IDR (or after an error): dropped, not shown as garbage
  kNoPicture,           // decoder accepted the data but has no picture yet (headers-only frame)
  kAdvertisement,       // PaVE advertisement frame, no data
  kUnsupportedCodec,    // not H.264 / MPEG-4 (e.g. AR.Drone 1.0 UVLC or P264)
  kBadDimensions,       // display size zero or larger than the decoded picture
  kDecodeError,         // libavcodec refused the data
  kCount
};
const char* toString(VideoDecodeStatus status);

// H.264 (PaVE codec 4) and MPEG-4 part 2 (codec 3) decoding with libavcodec, rgb8 conversion with
// libswscale. Frames before the first IDR are dropped; after a decode error it waits for the next
// IDR again. Not thread-safe: one instance per video stream.
class VideoDecoder
{
public:
  VideoDecoder();
  ~VideoDecoder();
  VideoDecoder(const VideoDecoder&) = delete;
  VideoDecoder& operator=(const VideoDecoder&) = delete;

  VideoDecodeStatus decode(const ardrone_protocol::PaveFrame& frame, DecodedImage& out);
  // Forget the stream (reconnect): wait for a new IDR.
  void reset();

  uint64_t count(VideoDecodeStatus s) const
  {
    return counts_[static_cast<size_t>(s)];
  }

private:
  struct Impl;
  VideoDecodeStatus convert(const ardrone_protocol::PaveHeader& header, double arrival_s, DecodedImage& out);
  VideoDecodeStatus record(VideoDecodeStatus s)
  {
    ++counts_[static_cast<size_t>(s)];
    return s;
  }
  std::unique_ptr<Impl> impl_;
  std::array<uint64_t, static_cast<size_t>(VideoDecodeStatus::kCount)> counts_{};
};

// True when the Annex-B payload holds an IDR slice (NAL type 5).
bool containsH264Idr(const uint8_t* data, size_t size);

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_VIDEO_DECODER_H
