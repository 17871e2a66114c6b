#include "ardrone_driver/ardrone1_camera.h"

#include <algorithm>

namespace ardrone_driver
{
bool ardrone1Views(int channel, int width, int height, Ardrone1Views& out)
{
  out = Ardrone1Views{};
  if (width <= 0 || height <= 0)
  {
    return false;
  }
  // The bottom image: the whole picture when the drone sends QCIF, else its top-left corner.
  const int bw = std::min(width, kArdrone1BottomWidthPx);
  const int bh = std::min(height, kArdrone1BottomHeightPx);
  switch (channel)
  {
    case 0:
      out.front = CropRect{0, 0, width, height};
      return true;
    case 1:
      out.bottom = CropRect{0, 0, bw, bh};
      return true;
    case 2:
      // Large front, small bottom inset in the top-left corner: the front image is the part of
      // the picture to the right of the inset's columns.
      if (width <= kArdrone1Channel2InsetWidthPx || height < kArdrone1Channel2InsetHeightPx)
      {
        return false;
      }
      out.bottom = CropRect{0, 0, kArdrone1Channel2InsetWidthPx, kArdrone1Channel2InsetHeightPx};
      out.front = CropRect{kArdrone1Channel2InsetWidthPx, 0, width - kArdrone1Channel2InsetWidthPx, height};
      return true;
    case 3:
      // Large bottom (176x144 corner), small front inset in its top-left corner.
      if (bw <= kArdrone1Channel3InsetWidthPx || bh < kArdrone1Channel3InsetHeightPx)
      {
        return false;
      }
      out.front = CropRect{0, 0, kArdrone1Channel3InsetWidthPx, kArdrone1Channel3InsetHeightPx};
      out.bottom = CropRect{kArdrone1Channel3InsetWidthPx, 0, bw - kArdrone1Channel3InsetWidthPx, bh};
      return true;
    default:
      return false;
  }
}

}  // namespace ardrone_driver
