#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ardrone_protocol/ardrone1_camera.h"

namespace ardrone_protocol
{
namespace
{
void expectRect(const CropRect& r, int x, int y, int w, int h)
{
  EXPECT_EQ(r.x, x);
  EXPECT_EQ(r.y, y);
  EXPECT_EQ(r.w, w);
  EXPECT_EQ(r.h, h);
}

TEST(Ardrone1Camera, ViewsOfTheStreamPicturePerChannel)
{
  Ardrone1Views v;
  ASSERT_TRUE(ardrone1Views(0, 320, 240, v));
  expectRect(v.front, 0, 0, 320, 240);
  EXPECT_TRUE(v.bottom.empty());

  ASSERT_TRUE(ardrone1Views(1, 320, 240, v));
  EXPECT_TRUE(v.front.empty());
  expectRect(v.bottom, 0, 0, 176, 144);

  ASSERT_TRUE(ardrone1Views(2, 320, 240, v));
  expectRect(v.bottom, 0, 0, 88, 72);
  expectRect(v.front, 88, 0, 232, 240);

  ASSERT_TRUE(ardrone1Views(3, 320, 240, v));
  expectRect(v.front, 0, 0, 58, 42);
  expectRect(v.bottom, 58, 0, 118, 144);
}

TEST(Ardrone1Camera, QcifPictureIsTheWholeBottomImage)
{
  Ardrone1Views v;
  ASSERT_TRUE(ardrone1Views(1, 176, 144, v));
  expectRect(v.bottom, 0, 0, 176, 144);
  ASSERT_TRUE(ardrone1Views(3, 176, 144, v));
  expectRect(v.bottom, 58, 0, 118, 144);
}

TEST(Ardrone1Camera, RefusesUnknownChannelsAndTinyPictures)
{
  Ardrone1Views v;
  EXPECT_FALSE(ardrone1Views(4, 320, 240, v));
  EXPECT_FALSE(ardrone1Views(-1, 320, 240, v));
  EXPECT_FALSE(ardrone1Views(0, 0, 240, v));
  EXPECT_FALSE(ardrone1Views(2, 88, 72, v));
  EXPECT_FALSE(ardrone1Views(3, 58, 42, v));
  EXPECT_TRUE(v.front.empty());
  EXPECT_TRUE(v.bottom.empty());
  // Every rectangle lies inside the picture.
  for (int ch = 0; ch < 4; ++ch)
  {
    for (int w : {88, 160, 176, 320, 352, 640})
    {
      const int h = w * 3 / 4;
      if (!ardrone1Views(ch, w, h, v))
      {
        continue;
      }
      for (const CropRect& r : {v.front, v.bottom})
      {
        if (!r.empty())
        {
          EXPECT_GE(r.x, 0);
          EXPECT_LE(r.x + r.w, w) << ch << " " << w;
          EXPECT_LE(r.y + r.h, h) << ch << " " << w;
        }
      }
    }
  }
}

// The geometry of every view: crops keep the camera's scale and shift its origin, the insets are
// the whole camera image shrunk.
TEST(Ardrone1Camera, ViewGeometryPerChannel)
{
  Ardrone1ViewGeometry g;
  ASSERT_TRUE(ardrone1ViewGeometry(0, false, 320, 240, g));
  EXPECT_EQ(g.camera_width, 320);
  EXPECT_EQ(g.width, 320);
  EXPECT_EQ(g.height, 240);
  EXPECT_DOUBLE_EQ(g.scale_x, 1.0);
  EXPECT_DOUBLE_EQ(g.offset_x, 0.0);
  EXPECT_FALSE(ardrone1ViewGeometry(0, true, 320, 240, g));
  EXPECT_FALSE(ardrone1ViewGeometry(1, false, 176, 144, g));

  ASSERT_TRUE(ardrone1ViewGeometry(1, true, 320, 240, g));  // the bottom corner of a QVGA buffer
  EXPECT_EQ(g.camera_width, 176);
  EXPECT_EQ(g.camera_height, 144);
  EXPECT_EQ(g.width, 176);
  EXPECT_EQ(g.height, 144);

  ASSERT_TRUE(ardrone1ViewGeometry(2, false, 320, 240, g));  // front, right of the inset's columns
  EXPECT_EQ(g.width, 232);
  EXPECT_EQ(g.height, 240);
  EXPECT_DOUBLE_EQ(g.offset_x, 88.0);
  EXPECT_DOUBLE_EQ(g.scale_x, 1.0);
  ASSERT_TRUE(ardrone1ViewGeometry(2, true, 320, 240, g));  // bottom inset: 176x144 halved
  EXPECT_EQ(g.camera_width, 176);
  EXPECT_EQ(g.width, 88);
  EXPECT_EQ(g.height, 72);
  EXPECT_DOUBLE_EQ(g.scale_x, 0.5);
  EXPECT_DOUBLE_EQ(g.scale_y, 0.5);
  EXPECT_DOUBLE_EQ(g.offset_x, 0.0);

  ASSERT_TRUE(ardrone1ViewGeometry(3, true, 176, 144, g));  // bottom, right of the inset's columns
  EXPECT_EQ(g.width, 118);
  EXPECT_EQ(g.height, 144);
  EXPECT_DOUBLE_EQ(g.offset_x, 58.0);
  ASSERT_TRUE(ardrone1ViewGeometry(3, false, 176, 144, g));  // front inset: 320x240 to 58x42
  EXPECT_EQ(g.camera_width, 320);
  EXPECT_EQ(g.camera_height, 240);
  EXPECT_EQ(g.width, 58);
  EXPECT_EQ(g.height, 42);
  EXPECT_DOUBLE_EQ(g.scale_x, 58.0 / 320.0);
  EXPECT_DOUBLE_EQ(g.scale_y, 42.0 / 240.0);
  EXPECT_FALSE(ardrone1ViewGeometry(4, false, 320, 240, g));
}

// Hand-computed intrinsics of each picture-in-picture view from the shipped pinhole estimates
// (bottom f 140.8, centre (88, 72); front f 200, centre (160, 120)).
TEST(Ardrone1Camera, ViewIntrinsicsByHand)
{
  const double kb[9] = {140.8, 0.0, 88.0, 0.0, 140.8, 72.0, 0.0, 0.0, 1.0};
  const double pb[12] = {140.8, 0.0, 88.0, 0.0, 0.0, 140.8, 72.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  const double kf[9] = {200.0, 0.0, 160.0, 0.0, 200.0, 120.0, 0.0, 0.0, 1.0};
  const double pf[12] = {200.0, 0.0, 160.0, 0.0, 0.0, 200.0, 120.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  struct Case
  {
    int channel;
    bool bottom;
    int w, h;
    double fx, fy, cx, cy;
  } cases[] = {
      {2, true, 320, 240, 70.4, 70.4, (88.0 + 0.5) * 0.5 - 0.5, (72.0 + 0.5) * 0.5 - 0.5},  // 43.75, 35.75
      {2, false, 320, 240, 200.0, 200.0, 160.0 - 88.0, 120.0},
      {3, true, 176, 144, 140.8, 140.8, 88.0 - 58.0, 72.0},
      {3, false, 176, 144, 36.25, 35.0, 160.5 * 0.18125 - 0.5, 120.5 * 0.175 - 0.5},  // 28.590625, 20.5875
      {1, true, 320, 240, 140.8, 140.8, 88.0, 72.0},
  };
  for (const Case& c : cases)
  {
    Ardrone1ViewGeometry g;
    ASSERT_TRUE(ardrone1ViewGeometry(c.channel, c.bottom, c.w, c.h, g));
    double k[9];
    double p[12];
    ardrone1ViewIntrinsics(g, c.bottom ? kb : kf, c.bottom ? pb : pf, k, p);
    const std::string what = "channel " + std::to_string(c.channel) + (c.bottom ? " bottom" : " front");
    EXPECT_NEAR(k[0], c.fx, 1e-9) << what;
    EXPECT_NEAR(k[4], c.fy, 1e-9) << what;
    EXPECT_NEAR(k[2], c.cx, 1e-9) << what;
    EXPECT_NEAR(k[5], c.cy, 1e-9) << what;
    EXPECT_DOUBLE_EQ(k[1], 0.0);
    EXPECT_DOUBLE_EQ(k[8], 1.0);
    EXPECT_NEAR(p[0], c.fx, 1e-9) << what;
    EXPECT_NEAR(p[2], c.cx, 1e-9) << what;
    EXPECT_NEAR(p[5], c.fy, 1e-9) << what;
    EXPECT_NEAR(p[6], c.cy, 1e-9) << what;
    EXPECT_DOUBLE_EQ(p[3], 0.0);
    EXPECT_DOUBLE_EQ(p[10], 1.0);
  }
}

// The geometry is the inverse of the composition the emulator sends: camera images that are ramps
// (red = column, green = row, of the camera's own pixels) come back, in every view of every
// channel, with the values the geometry predicts for each view pixel.
TEST(Ardrone1Camera, ViewGeometryInvertsTheComposedPicture)
{
  auto ramp = [](int w, int h, uint8_t blue)
  {
    std::vector<uint8_t> img(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        uint8_t* px = &img[(static_cast<size_t>(y) * w + x) * 3];
        px[0] = static_cast<uint8_t>(x * 255 / (w - 1));
        px[1] = static_cast<uint8_t>(y * 255 / (h - 1));
        px[2] = blue;
      }
    }
    return img;
  };
  const std::vector<uint8_t> front = ramp(kArdrone1FrontWidthPx, kArdrone1FrontHeightPx, 40);
  const std::vector<uint8_t> bottom = ramp(kArdrone1BottomWidthPx, kArdrone1BottomHeightPx, 200);
  for (int channel = 0; channel < 4; ++channel)
  {
    std::vector<uint8_t> picture;
    int pw = 0;
    int ph = 0;
    composeArdrone1Picture(channel, front.data(), bottom.data(), picture, pw, ph);
    Ardrone1Views views;
    ASSERT_TRUE(ardrone1Views(channel, pw, ph, views));
    for (bool is_bottom : {false, true})
    {
      Ardrone1ViewGeometry g;
      if (!ardrone1ViewGeometry(channel, is_bottom, pw, ph, g))
      {
        continue;
      }
      const CropRect& r = is_bottom ? views.bottom : views.front;
      ASSERT_EQ(r.w, g.width);
      ASSERT_EQ(r.h, g.height);
      int checked = 0;
      for (int y = 0; y < g.height; y += 5)
      {
        for (int x = 0; x < g.width; x += 7)
        {
          // The camera pixel this view pixel shows, and the ramp's value there.
          const double u = g.offset_x + (x + 0.5) / g.scale_x - 0.5;
          const double v = g.offset_y + (y + 0.5) / g.scale_y - 0.5;
          const double red = u * 255.0 / (g.camera_width - 1);
          const double green = v * 255.0 / (g.camera_height - 1);
          const uint8_t* px = &picture[(static_cast<size_t>(r.y + y) * pw + r.x + x) * 3];
          const std::string what = "channel " + std::to_string(channel) + (is_bottom ? " bottom" : " front") + " at " +
                                   std::to_string(x) + "," + std::to_string(y);
          EXPECT_NEAR(px[0], red, 2.5) << what;
          EXPECT_NEAR(px[1], green, 2.5) << what;
          EXPECT_EQ(px[2], is_bottom ? 200 : 40) << what;
          ++checked;
        }
      }
      EXPECT_GT(checked, 50);
    }
  }
}

}  // namespace
}  // namespace ardrone_protocol
