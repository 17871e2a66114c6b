#ifndef ARDRONE_EMULATOR_VIDEO_STREAM_H
#define ARDRONE_EMULATOR_VIDEO_STREAM_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "visual_map/camera_model.h"

namespace ardrone_emulator
{
// The AR.Drone 2.0 live stream (video:video_codec 129, H264_360P): 640x360 displayed, encoded as
// 640x368 (whole macroblocks), as the PaVE header announces (docs/PROTOCOL.md §5.1, 5.3).
constexpr int kStreamWidthPx = 640;
constexpr int kStreamHeightPx = 360;
constexpr int kStreamEncodedHeightPx = 368;

// How a camera image becomes the stream picture: scaled uniformly to the stream width (the
// AR.Drone 2 upscales its 320x240 bottom sensor, square pixels), then the rows centred on the
// stream height: cropped when taller (4:3 -> 16:9 drops 60 rows top and bottom of the 640x480
// upscale), padded with black when shorter. Pixel centres follow OpenCV / CameraInfo (pixel
// (0, 0) is the centre of the top-left pixel): u_stream = scale_x (u + 0.5) - 0.5, v_stream =
// scale_y (v + 0.5) - 0.5 - crop_rows.
struct StreamMapping
{
  double scale_x = 1.0;  // stream width / camera width
  double scale_y = 1.0;  // scaled height / camera height (equal to scale_x up to the rounding of the height)
  int scaled_height_px = kStreamHeightPx;
  int crop_rows = 0;  // rows dropped at the top of the scaled image (negative: black rows added)

  // Stream pixel of a camera pixel.
  double u(double u_camera) const
  {
    return scale_x * (u_camera + 0.5) - 0.5;
  }
  double v(double v_camera) const
  {
    return scale_y * (v_camera + 0.5) - 0.5 - crop_rows;
  }
};

// The mapping for a width x height camera. Throws std::invalid_argument for a non-positive size.
StreamMapping streamMapping(int width_px, int height_px);

// The camera image (CV_8UC3) as the 640x360 stream picture (bilinear upscale, crop or pad).
void toStreamImage(const cv::Mat& image, cv::Mat* stream_image);

// The intrinsics of the stream picture: the camera's, scaled and shifted by streamMapping (the
// distortion coefficients act on normalised coordinates and stay the same). This is the
// calibration the driver needs for the emulated camera (config/camera_info/*_emulated.yaml).
visual_map::CameraIntrinsics streamIntrinsics(const visual_map::CameraIntrinsics& camera);

// "" when `expected` describes the same camera as `actual` (same size, fx, fy, cx, cy within
// tolerance_px, distortion within 1e-6), else what differs.
std::string compareIntrinsics(const visual_map::CameraIntrinsics& expected, const visual_map::CameraIntrinsics& actual,
                              double tolerance_px);

// A camera_info_manager / camera_calibration YAML for the intrinsics.
std::string cameraInfoYaml(const visual_map::CameraIntrinsics& intrinsics, const std::string& camera_name);

// One encoded picture: H.264 Annex B, SPS and PPS first on IDR frames, no SEI.
struct EncodedFrame
{
  std::vector<uint8_t> annexb;
  bool idr = false;
  uint8_t sps_bytes = 0;  // start code included; 0 when the frame carries none
  uint8_t pps_bytes = 0;
};

// libavcodec's libx264 as the AR.Drone 2 firmware's encoder stands in: baseline-like low latency
// (preset ultrafast, tune zerolatency, no B-frames, one thread), a keyframe every gop_frames,
// SPS/PPS repeated on every IDR, constant bitrate target. Input: the 640x360 RGB stream picture,
// padded to 640x368 by repeating its last row. Not thread-safe.
class H264Encoder
{
public:
  struct Params
  {
    int fps = 15;
    int gop_frames = 30;
    int bitrate_kbps = 2000;
    void validate() const;
  };

  // Throws std::runtime_error when libx264 is unavailable or refuses the settings.
  explicit H264Encoder(const Params& params);
  ~H264Encoder();
  H264Encoder(const H264Encoder&) = delete;
  H264Encoder& operator=(const H264Encoder&) = delete;

  // Encodes one picture (CV_8UC3 RGB, 640x360); force_idr makes it an IDR (a new client must be
  // able to start decoding at once). Returns false (out untouched) if libavcodec fails.
  bool encode(const cv::Mat& rgb, bool force_idr, EncodedFrame* out);
  // New target bitrate from the next frame on (video:bitrate); values outside [100, 20000] are
  // clamped.
  void setBitrate(int bitrate_kbps);
  const Params& params() const
  {
    return params_;
  }
  uint64_t framesEncoded() const
  {
    return frames_;
  }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Params params_;
  uint64_t frames_ = 0;
};

// One PaVE frame (docs/PROTOCOL.md §5.1) around an encoded picture: signature, version 2, codec
// 4 (H.264), 64-byte header, 640x368 encoded / 640x360 displayed, frame number, timestamp in ms of
// the drone clock, frame type IDR (1) or P (3), SPS/PPS sizes, stream id 1 (H264_360p), the stream
// byte position of the payload.
std::vector<uint8_t> paveFrame(const EncodedFrame& frame, uint32_t frame_number, uint32_t timestamp_ms,
                               uint64_t stream_byte_position);

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_VIDEO_STREAM_H
