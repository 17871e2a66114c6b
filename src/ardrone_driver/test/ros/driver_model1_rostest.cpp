// The AR.Drone 1.0 cases of driver_rostest: the driver node model1/ardrone_driver (driver.test, model
// 1) against the emulator as an AR.Drone 1.0 (drone_model 1, in the test process: g_peer1) on ports
// of its own. The same AT/navdata path as the 2.0 with no magnetometer, the 1.0's configuration (UVLC
// codec), and UDP UVLC video decoded onto the bottom topic, with the emulator's video faults: every
// fourth datagram garbage, which the driver must count and drop, and a silent stream, after which
// the driver sends the wake-up byte again.

#include <ardrone_msgs/Navdata.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/uvlc_codec.h"
#include "emulated_drone.h"
#include "rostest_helpers.h"

namespace ardrone_driver
{
namespace
{
const char* const kNode1 = "model1/ardrone_driver";

TEST(Model1, A_NavdataAndConfiguration)
{
  ASSERT_TRUE(waitFor([] { return g_peer1->haveDriver(); }, 20.0)) << "no navdata trigger from the driver";
  ASSERT_TRUE(waitFor([] { return g_peer1->configs().size() >= 13; }, 15.0));
  const auto c = g_peer1->configs();
  EXPECT_EQ(c[0], (std::pair<std::string, std::string>{"general:navdata_demo", "FALSE"}));
  EXPECT_NE(std::find(c.begin(), c.end(), std::make_pair(std::string("video:video_codec"), std::string("32"))),
            c.end());  // UVLC, set by the launch include for model:=1
  g_driver1.navdata.clear();
  ASSERT_TRUE(waitFor([] { return g_driver1.navdata.size() >= 20; }, 10.0));
  EXPECT_FLOAT_EQ(g_driver1.navdata.last()->battery_percent, 73.0f);
  EXPECT_EQ(g_driver1.navdata.last()->options_present & (1u << ardrone_protocol::kTagMagneto), 0u);
  EXPECT_EQ(g_driver1.mag.size(), 0u);  // no magnetometer on 1.0: /ardrone/mag is not published
  ASSERT_TRUE(
      waitFor([] { return lastLinkLevel(nullptr, nullptr, kNode1) == diagnostic_msgs::DiagnosticStatus::OK; }, 10.0));
}

TEST(Model1, B_UvlcVideoDecodedOnTheBottomTopic)
{
  ASSERT_TRUE(waitFor([] { return g_peer1->videoConnections() >= 1; }, 10.0)) << "no UDP video wake-up byte";
  // The launch asks for the bottom camera: 176x144 rgb8 images with their camera_info, at about the
  // emulator's 15 fps less the garbage quarter.
  Recorder<sensor_msgs::Image>& bottom = g_driver1.bottom;
  ASSERT_TRUE(waitFor([&] { return bottom.size() >= 5; }, 10.0)) << "no bottom image from the UVLC stream";
  // Never more than the camera's 15 fps (30 in 2 s: no image published twice); at least 10, waited for
  // (a loaded machine slows the emulator's camera down, which a fixed 2 s window counted as lost images).
  bottom.clear();
  ros::WallDuration(2.0).sleep();
  EXPECT_LE(bottom.size(), 30u);
  EXPECT_TRUE(waitFor([&] { return bottom.size() >= 10; }, 10.0)) << bottom.size() << " bottom images";
  const auto images = bottom.copy();
  for (const auto& m : images)
  {
    EXPECT_EQ(m.first->width, 176u);
    EXPECT_EQ(m.first->height, 144u);
    EXPECT_EQ(m.first->encoding, "rgb8");
    EXPECT_EQ(m.first->step, 176u * 3u);
  }
  ASSERT_FALSE(images.empty());
  // Decoded within the codec's error: the image against the pictures the emulator composed (the
  // drone stands still with the noise off, so the latest ones show what it decoded).
  const sensor_msgs::Image& img = *images.back().first;
  double best_db = 0.0;
  for (const cv::Mat& picture : g_peer1->composedPictures())
  {
    if (picture.cols == 176 && picture.rows == 144 && img.data.size() == picture.total() * 3)
    {
      best_db = std::max(best_db, ardrone_protocol::psnr8(img.data.data(), picture.data, img.data.size()));
    }
  }
  EXPECT_GT(best_db, 30.0) << "decoded bottom image vs the emulator's composed pictures";
  testing::Test::RecordProperty("bottom_psnr_db", std::to_string(best_db));
  EXPECT_GE(g_driver1.bottom_info.size(), 1u);
  EXPECT_EQ(g_driver1.front.size(), 0u);
  // The garbage datagrams are counted by reason in the video diagnostics.
  EXPECT_GT(g_peer1->videoFaults().counters().replaced, 2u);
  std::map<std::string, std::string> values;
  std::string message;
  ASSERT_TRUE(waitFor(
      [&]
      {
        for (const auto& d : g_diagnostics.copy())
        {
          values.clear();
          if (diagLevel(*d.first, "video", &message, &values, kNode1) == diagnostic_msgs::DiagnosticStatus::OK &&
              values.count("UVLC: bad start code") && std::stoi(values["UVLC: bad start code"]) > 2 &&
              values.count("UVLC pictures") && std::stoi(values["UVLC pictures"]) > 10)
          {
            return true;
          }
        }
        return false;
      },
      10.0))
      << message;
  // A silent stream gets the wake-up byte again (the SDK re-sends it after a 1 s read timeout).
  const int before = g_peer1->videoConnections();
  g_peer1->videoFaults().setPaused(true);
  EXPECT_TRUE(waitFor([&] { return g_peer1->videoConnections() > before; }, 5.0));
  g_peer1->videoFaults().setPaused(false);
}

}  // namespace
}  // namespace ardrone_driver
