#ifndef ARDRONE_DRIVER_ARDRONE1_CAMERA_H
#define ARDRONE_DRIVER_ARDRONE1_CAMERA_H

#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/ardrone1_camera.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_driver
{
// The AR.Drone 1.0's camera layout per video channel is a protocol fact (ardrone_protocol's
// ardrone1_camera.h, shared with the emulator); the driver cuts decoded pictures along it.
using ardrone_protocol::Ardrone1ViewGeometry;
using ardrone_protocol::ardrone1ViewGeometry;
using ardrone_protocol::ardrone1ViewIntrinsics;
using ardrone_protocol::Ardrone1Views;
using ardrone_protocol::ardrone1Views;
using ardrone_protocol::CropRect;

// The camera images a decoded picture carries on `channel` (the acknowledged video:video_channel),
// as rgb8 DecodedImages stamped with the picture's frame number and arrival_s. Returns a bit mask:
// kArdrone1Front if `front` was filled, kArdrone1Bottom if `bottom` was; 0 for an unknown channel
// or a picture too small for the layout.
constexpr int kArdrone1Front = 1;
constexpr int kArdrone1Bottom = 2;
int ardrone1Images(const ardrone_protocol::YuvPicture& picture, int channel, double arrival_s, DecodedImage& front,
                   DecodedImage& bottom);

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_ARDRONE1_CAMERA_H
