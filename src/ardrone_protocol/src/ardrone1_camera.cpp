#include "ardrone_protocol/ardrone1_camera.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace ardrone_protocol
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

bool ardrone1ViewGeometry(int channel, bool bottom, int width, int height, Ardrone1ViewGeometry& out)
{
  out = Ardrone1ViewGeometry{};
  Ardrone1Views v;
  if (!ardrone1Views(channel, width, height, v))
  {
    return false;
  }
  const CropRect& r = bottom ? v.bottom : v.front;
  if (r.empty())
  {
    return false;
  }
  out.camera_width = bottom ? kArdrone1BottomWidthPx : kArdrone1FrontWidthPx;
  out.camera_height = bottom ? kArdrone1BottomHeightPx : kArdrone1FrontHeightPx;
  out.width = r.w;
  out.height = r.h;
  // The insets: channel 2's bottom view, channel 3's front view. Everything else is a crop of the
  // camera image at the rectangle's place (channel 0 and 1 at the origin).
  const bool inset = (channel == 2 && bottom) || (channel == 3 && !bottom);
  if (inset)
  {
    out.scale_x = static_cast<double>(r.w) / out.camera_width;
    out.scale_y = static_cast<double>(r.h) / out.camera_height;
  }
  else
  {
    out.offset_x = r.x;
    out.offset_y = r.y;
  }
  return true;
}

void ardrone1ViewIntrinsics(const Ardrone1ViewGeometry& g, const double* k, const double* p, double* k_out,
                            double* p_out)
{
  const double sx = g.scale_x;
  const double sy = g.scale_y;
  // Row 0 of K and P maps to u, row 1 to v: u' = (u - ox + 0.5) * sx - 0.5 with u = row0 . X / w.
  // Scaling the row by sx and adding ((0.5 - ox) * sx - 0.5) times the last row does exactly that.
  const double ax = (0.5 - g.offset_x) * sx - 0.5;
  const double ay = (0.5 - g.offset_y) * sy - 0.5;
  double kk[9];
  double pp[12];
  for (int c = 0; c < 3; ++c)
  {
    kk[c] = k[c] * sx + ax * k[6 + c];
    kk[3 + c] = k[3 + c] * sy + ay * k[6 + c];
    kk[6 + c] = k[6 + c];
  }
  for (int c = 0; c < 4; ++c)
  {
    pp[c] = p[c] * sx + ax * p[8 + c];
    pp[4 + c] = p[4 + c] * sy + ay * p[8 + c];
    pp[8 + c] = p[8 + c];
  }
  std::copy(kk, kk + 9, k_out);
  std::copy(pp, pp + 12, p_out);
}

void resizeRgbArea(const uint8_t* src, int src_w, int src_h, uint8_t* dst, int dst_w, int dst_h, size_t dst_step)
{
  for (int y = 0; y < dst_h; ++y)
  {
    const int y0 = y * src_h / dst_h;
    const int y1 = std::max(y0 + 1, (y + 1) * src_h / dst_h);
    for (int x = 0; x < dst_w; ++x)
    {
      const int x0 = x * src_w / dst_w;
      const int x1 = std::max(x0 + 1, (x + 1) * src_w / dst_w);
      int sum[3] = {0, 0, 0};
      for (int sy = y0; sy < y1; ++sy)
      {
        const uint8_t* p = src + (static_cast<size_t>(sy) * src_w + x0) * 3;
        for (int sx = x0; sx < x1; ++sx, p += 3)
        {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      const int n = (y1 - y0) * (x1 - x0);
      uint8_t* d = dst + y * dst_step + x * 3;
      for (int c = 0; c < 3; ++c)
      {
        d[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
      }
    }
  }
}

void composeArdrone1Picture(int channel, const uint8_t* front_rgb, const uint8_t* bottom_rgb, std::vector<uint8_t>& rgb,
                            int& width, int& height)
{
  if (channel < 0 || channel > 3)
  {
    throw std::invalid_argument("composeArdrone1Picture: channel " + std::to_string(channel) + " (must be 0..3)");
  }
  if (front_rgb == nullptr || bottom_rgb == nullptr)
  {
    throw std::invalid_argument("composeArdrone1Picture: both camera images are needed");
  }
  const bool front_large = channel == 0 || channel == 2;
  width = front_large ? kArdrone1FrontWidthPx : kArdrone1BottomWidthPx;
  height = front_large ? kArdrone1FrontHeightPx : kArdrone1BottomHeightPx;
  const uint8_t* large = front_large ? front_rgb : bottom_rgb;
  rgb.assign(large, large + static_cast<size_t>(width) * height * 3);
  const size_t step = static_cast<size_t>(width) * 3;
  if (channel == 2)
  {
    resizeRgbArea(bottom_rgb, kArdrone1BottomWidthPx, kArdrone1BottomHeightPx, rgb.data(),
                  kArdrone1Channel2InsetWidthPx, kArdrone1Channel2InsetHeightPx, step);
  }
  else if (channel == 3)
  {
    resizeRgbArea(front_rgb, kArdrone1FrontWidthPx, kArdrone1FrontHeightPx, rgb.data(), kArdrone1Channel3InsetWidthPx,
                  kArdrone1Channel3InsetHeightPx, step);
  }
}

}  // namespace ardrone_protocol
