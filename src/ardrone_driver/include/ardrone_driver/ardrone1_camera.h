#ifndef ARDRONE_DRIVER_ARDRONE1_CAMERA_H
#define ARDRONE_DRIVER_ARDRONE1_CAMERA_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ardrone_driver/uvlc_codec.h"
#include "ardrone_driver/video_decoder.h"

namespace ardrone_driver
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

// The camera images a decoded picture carries on `channel` (the acknowledged video:video_channel),
// as rgb8 DecodedImages stamped with the picture's frame number and arrival_s. Returns a bit mask:
// kArdrone1Front if `front` was filled, kArdrone1Bottom if `bottom` was; 0 for an unknown channel
// or a picture too small for the layout.
constexpr int kArdrone1Front = 1;
constexpr int kArdrone1Bottom = 2;
int ardrone1Images(const YuvPicture& picture, int channel, double arrival_s, DecodedImage& front, DecodedImage& bottom);

// Area-average resampling of packed rgb8 (for the insets and for the emulator's camera images).
void resizeRgbArea(const uint8_t* src, int src_w, int src_h, uint8_t* dst, int dst_w, int dst_h, size_t dst_step);

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_ARDRONE1_CAMERA_H
