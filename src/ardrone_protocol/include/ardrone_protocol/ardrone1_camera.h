#ifndef ARDRONE_PROTOCOL_ARDRONE1_CAMERA_H
#define ARDRONE_PROTOCOL_ARDRONE1_CAMERA_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ardrone_protocol
{
// Where the front and bottom images sit in a decoded AR.Drone 1.0 picture, by the acknowledged
// video:video_channel (docs/VIDEO_ARDRONE1.md): 0 front, 1 bottom, 2 front with a bottom inset,
// 3 bottom with a front inset. The bottom camera is 176x144 (QCIF) and sits in the top-left corner
// of the 320x240 stream picture; the insets are 88x72 (channel 2) and 58x42 (channel 3) in the
// top-left corner, as ardrone_autonomy crops them (its constants: 174x144, 87x72, 58x42).
struct CropRect
{
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
  bool empty() const
  {
    return w <= 0 || h <= 0;
  }
};

struct Ardrone1Views
{
  CropRect front;   // empty when the picture carries no front image
  CropRect bottom;  // empty when the picture carries no bottom image
};

constexpr int kArdrone1FrontWidthPx = 320;
constexpr int kArdrone1FrontHeightPx = 240;
constexpr int kArdrone1BottomWidthPx = 176;
constexpr int kArdrone1BottomHeightPx = 144;
constexpr int kArdrone1Channel2InsetWidthPx = 88;
constexpr int kArdrone1Channel2InsetHeightPx = 72;
constexpr int kArdrone1Channel3InsetWidthPx = 58;
constexpr int kArdrone1Channel3InsetHeightPx = 42;

// The views of a width x height picture on `channel`; false for a channel outside 0..3 or a
// picture too small for the layout. Every rectangle returned lies inside the picture.
bool ardrone1Views(int channel, int width, int height, Ardrone1Views& out);

// The picture a 1.0 sends on `channel`, composed from the two cameras' images (packed rgb8):
// front 320x240, bottom 176x144. Channels 0 and 2 give a 320x240 picture (front; front with the
// bottom image shrunk into the 88x72 inset), channels 1 and 3 a 176x144 one (bottom; bottom with the
// front image shrunk into the 58x42 inset). The inverse of ardrone1Views() for the emulator. Throws
// std::invalid_argument on a channel outside 0..3 or wrongly sized images.
void composeArdrone1Picture(int channel, const uint8_t* front_rgb, const uint8_t* bottom_rgb, std::vector<uint8_t>& rgb,
                            int& width, int& height);

// Where a view's pixels come from in its camera's full image (front 320x240, bottom 176x144):
// camera pixel = offset + (view pixel + 0.5) / scale - 0.5 (pixel centres at integer coordinates,
// as in sensor_msgs/CameraInfo). A crop has scale 1 and an offset; a picture-in-picture inset is the
// whole camera image shrunk (resizeRgbArea) to the inset, offset 0 and scale inset / camera size.
struct Ardrone1ViewGeometry
{
  int camera_width = 0;  // the camera's full image, which its calibration describes
  int camera_height = 0;
  double offset_x = 0.0;
  double offset_y = 0.0;
  double scale_x = 1.0;
  double scale_y = 1.0;
  int width = 0;  // the view, as published
  int height = 0;
};

// The geometry of the front (bottom = false) or bottom view of a width x height picture on
// `channel`; false when that picture carries no such view (ardrone1Views()).
bool ardrone1ViewGeometry(int channel, bool bottom, int width, int height, Ardrone1ViewGeometry& out);

// Pinhole intrinsics of a view from those of its full camera image: K (3x3) and P (3x4), row-major,
// fx' = fx * sx, cx' = (cx - ox + 0.5) * sx - 0.5 (same for y); the distortion coefficients act on
// normalised coordinates and stay as they are. k_out/p_out may alias k/p.
void ardrone1ViewIntrinsics(const Ardrone1ViewGeometry& g, const double* k, const double* p, double* k_out,
                            double* p_out);

// Area-average resampling of packed rgb8 (for the insets and for the emulator's camera images).
void resizeRgbArea(const uint8_t* src, int src_w, int src_h, uint8_t* dst, int dst_w, int dst_h, size_t dst_step);

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_ARDRONE1_CAMERA_H
