#include <gtest/gtest.h>

#include "ardrone_driver/ardrone1_camera.h"

namespace ardrone_driver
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

}  // namespace
}  // namespace ardrone_driver
