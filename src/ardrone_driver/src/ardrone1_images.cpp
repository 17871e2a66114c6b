#include "ardrone_driver/ardrone1_camera.h"

#include <utility>

namespace ardrone_driver
{
using ardrone_protocol::rgbFromYuv;
using ardrone_protocol::YuvPicture;

int ardrone1Images(const YuvPicture& picture, int channel, double arrival_s, DecodedImage& front, DecodedImage& bottom)
{
  Ardrone1Views v;
  if (!ardrone1Views(channel, picture.header.width, picture.header.height, v))
  {
    return 0;
  }
  int filled = 0;
  const std::pair<const CropRect*, DecodedImage*> views[2] = {{&v.front, &front}, {&v.bottom, &bottom}};
  for (int k = 0; k < 2; ++k)
  {
    const CropRect& r = *views[k].first;
    DecodedImage& img = *views[k].second;
    if (r.empty() || !rgbFromYuv(picture, r.x, r.y, r.w, r.h, img.rgb))
    {
      continue;
    }
    img.width = static_cast<uint32_t>(r.w);
    img.height = static_cast<uint32_t>(r.h);
    img.frame_number = picture.header.frame_number;
    img.timestamp_ms = 0;  // UVLC pictures carry no drone timestamp
    img.arrival_s = arrival_s;
    filled |= k == 0 ? kArdrone1Front : kArdrone1Bottom;
  }
  return filled;
}

}  // namespace ardrone_driver
