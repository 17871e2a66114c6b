// rostest of ardrone_driver_node against the real emulator (ardrone_emulator's Emulator, in this
// process, on the ports the .test file gives the driver): the simulator behind the AR.Drone 2.0
// protocol, its H.264 stream, its configuration dump, with the emulator's fault injection for what
// a well-behaved drone never does: navdata pinned to crafted values (so that every conversion is
// checked against known numbers), a navdata pause, foreign sources, a reboot. The tests run in
// order (one driver process for all of them): handshake, topics, images, commands, services,
// foreign sources, link loss and reconnection, drone reboot. The same executable flies the launch's
// second driver node, model1/ardrone_driver, against an emulated AR.Drone 1.0
// (driver_model1_rostest.cpp).

#include <ardrone_msgs/CamSelect.h>
#include <ardrone_msgs/FlightAnim.h>
#include <ardrone_msgs/LedAnim.h>
#include <ardrone_msgs/Navdata.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "ardrone_emulator/fault_injection.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/navdata.h"
#include "emulated_drone.h"
#include "rostest_helpers.h"

namespace ardrone_driver
{
namespace
{
constexpr double kNavdataLatency = 0.01;
constexpr double kVideoLatency = 0.02;
constexpr double kDeg = M_PI / 180.0;

void publishFor(ros::Publisher& pub, const geometry_msgs::Twist& t, double seconds)
{
  const double end = wallNow() + seconds;
  while (wallNow() < end)
  {
    pub.publish(t);
    ros::WallDuration(0.05).sleep();
  }
}

TEST(Driver, A_HandshakeBootstrapToFullMode)
{
  ASSERT_TRUE(waitFor([] { return g_peer->haveDriver(); }, 20.0)) << "no navdata trigger from the driver";
  EXPECT_GE(g_peer->triggers(), 1);
  // The whole startup configuration, one key at a time, acknowledged.
  ASSERT_TRUE(waitFor([] { return g_peer->configs().size() >= 13; }, 15.0));
  const auto c = g_peer->configs();
  EXPECT_EQ(c[0], (std::pair<std::string, std::string>{"general:navdata_demo", "FALSE"}));
  const auto pos = [&](const std::string& key)
  { return std::find_if(c.begin(), c.end(), [&](const auto& kv) { return kv.first == key; }) - c.begin(); };
  EXPECT_LT(pos("custom:session_id"), pos("control:outdoor"));
  EXPECT_LT(pos("control:outdoor"), pos("control:euler_angle_max"));
  EXPECT_LT(pos("control:euler_angle_max"), pos("control:control_vz_max"));
  EXPECT_LT(pos("control:control_yaw"), pos("control:altitude_max"));
  EXPECT_LT(pos("video:video_channel"), pos("video:video_codec"));
  EXPECT_EQ(c[pos("video:video_channel")].second, "1");  // camera:=bottom
  EXPECT_EQ(c[pos("video:video_codec")].second, "129");
  // Each CONFIG was answered by AT*CTRL=5 (ACK handshake) before the next one.
  EXPECT_TRUE(waitFor([&] { return g_peer->commands("CTRL").size() >= c.size(); }, 5.0));
  EXPECT_EQ(g_peer->commands("CONFIG_IDS").size(), c.size() - 1);
  // Link diagnostics report connected, with the firmware from the configuration dump.
  std::map<std::string, std::string> values;
  ASSERT_TRUE(waitFor(
      [&]
      {
        values.clear();
        return lastLinkLevel(nullptr, &values) == diagnostic_msgs::DiagnosticStatus::OK &&
               values["firmware"] == "2.4.8";
      },
      10.0));
  EXPECT_TRUE(g_peer->dumpSent());
  EXPECT_EQ(values["name"], "rostest emulator");
  EXPECT_EQ(values["active camera"], "bottom");
  EXPECT_EQ(g_peer->atParseErrors(), 0);
}

TEST(Driver, B_NavdataTopicsValuesAndStamps)
{
  g_navdata.clear();
  ASSERT_TRUE(waitFor([] { return g_navdata.size() >= 50 && g_imu.size() > 0 && g_mag.size() > 0; }, 10.0));
  const auto msgs = g_navdata.copy();
  uint32_t last_seq = 0;
  for (const auto& m : msgs)
  {
    const ardrone_msgs::Navdata& n = *m.first;
    // Never out of order, never repeated (but the emulator restarts its sequence after a com-watchdog
    // event, which a loaded machine may cause).
    if ((n.state & ardrone_protocol::kStateComWatchdog) == 0)
    {
      EXPECT_GT(n.sequence, last_seq);
    }
    last_seq = n.sequence;
    // Stamp = arrival - navdata_latency_s: after the peer sent it, before the test received it.
    const double sent = g_peer->sendTime(n.sequence);
    ASSERT_GT(sent, 0.0);
    EXPECT_GE(n.header.stamp.toSec() + kNavdataLatency, sent - 1e-4) << n.sequence;
    EXPECT_LE(n.header.stamp.toSec() + kNavdataLatency, m.second + 1e-4) << n.sequence;
  }
  const ardrone_msgs::Navdata& n = *msgs.back().first;
  EXPECT_EQ(n.header.frame_id, "base_link");
  EXPECT_FLOAT_EQ(n.battery_percent, 73.0f);
  EXPECT_NEAR(n.battery_voltage, 12.0, 1e-6);
  EXPECT_EQ(n.ctrl_state_major, ardrone_msgs::Navdata::CTRL_HOVERING);
  EXPECT_NEAR(n.roll, -2.0 * kDeg, 1e-6);
  EXPECT_NEAR(n.pitch, -1.0 * kDeg, 1e-6);
  EXPECT_NEAR(n.yaw, -90.0 * kDeg, 1e-6);
  EXPECT_NEAR(n.altitude, 0.812, 1e-6);
  EXPECT_NEAR(n.velocity.x, 0.5, 1e-6);
  EXPECT_NEAR(n.velocity.y, 0.25, 1e-6);
  EXPECT_NEAR(n.velocity.z, -0.1, 1e-6);
  EXPECT_NEAR(n.drone_time, 100.0 + n.sequence * 0.005, 2e-6);
  EXPECT_FALSE(n.navdata_bootstrap);
  EXPECT_FLOAT_EQ(n.pressure, 101325.0f);

  const sensor_msgs::Imu& imu = *g_imu.last();
  EXPECT_EQ(imu.header.frame_id, "base_link");
  EXPECT_NEAR(imu.linear_acceleration.z, 9.80665, 1e-5);
  EXPECT_NEAR(imu.angular_velocity.x, 10.0 * kDeg, 1e-6);
  EXPECT_NEAR(imu.angular_velocity.z, 20.0 * kDeg, 1e-6);
  // yaw -90 deg (drone psi +90 clockwise) dominates the quaternion.
  EXPECT_NEAR(std::atan2(2 * (imu.orientation.w * imu.orientation.z + imu.orientation.x * imu.orientation.y),
                         1 - 2 * (imu.orientation.y * imu.orientation.y + imu.orientation.z * imu.orientation.z)),
              -M_PI / 2, 1e-6);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[8], 0.1 * 0.1);  // config/driver.yaml yaw sigma
  const auto& v = *g_velocity.last();
  EXPECT_NEAR(v.twist.twist.linear.x, 0.5, 1e-6);
  EXPECT_NEAR(v.twist.twist.linear.y, 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(v.twist.covariance[0], 0.01);
  // Each echo once: at most config/driver.yaml's sonar_rate_hz (25 Hz) while navdata runs at 200 Hz.
  g_navdata.clear();
  g_sonar.clear();
  ASSERT_TRUE(waitFor([] { return g_navdata.size() >= 200; }, 10.0));
  const auto sonar = g_sonar.copy();
  ASSERT_GE(sonar.size(), 2u);
  for (size_t i = 1; i < sonar.size(); ++i)
  {
    EXPECT_GE((sonar[i].first->header.stamp - sonar[i - 1].first->header.stamp).toSec(), 0.98 / 25.0);
  }
  EXPECT_LE(sonar.size(), g_navdata.size() / 6);
  const auto& r = *g_sonar.last();
  EXPECT_EQ(r.header.frame_id, "sonar_link");
  EXPECT_NEAR(r.range, 0.805, 1e-6);
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_NEAR(r.field_of_view, 0.45, 1e-6);
  const auto& mag = *g_mag.last();
  EXPECT_NEAR(mag.magnetic_field.x, 2e-5, 1e-12);
  EXPECT_NEAR(mag.magnetic_field.y, -1e-5, 1e-12);
  EXPECT_NEAR(mag.magnetic_field.z, 3e-5, 1e-12);
}

TEST(Driver, C_ImagesCameraInfoAndTf)
{
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 10 && g_bottom_info.size() >= 10; }, 15.0));
  EXPECT_EQ(g_front.size(), 0u);  // video_channel 1: nothing is labelled front
  const auto images = g_bottom.copy();
  for (const auto& m : images)
  {
    const sensor_msgs::Image& img = *m.first;
    EXPECT_EQ(img.width, 640u);
    EXPECT_EQ(img.height, 360u);
    EXPECT_EQ(img.encoding, "rgb8");
    EXPECT_EQ(img.step, 1920u);
    EXPECT_EQ(img.data.size(), 640u * 360 * 3);
    EXPECT_EQ(img.header.frame_id, "bottom_camera");
    EXPECT_GE(img.header.stamp.toSec() + kVideoLatency, g_peer->firstVideoSend() - 1e-4);
    EXPECT_LE(img.header.stamp.toSec() + kVideoLatency, m.second + 1e-4);
  }
  const sensor_msgs::CameraInfo& info = *g_bottom_info.last();
  EXPECT_EQ(info.header.frame_id, "bottom_camera");
  EXPECT_EQ(info.width, 640u);
  EXPECT_EQ(info.height, 360u);
  EXPECT_DOUBLE_EQ(info.K[0], 700.5);  // config/camera_info/ardrone2_bottom.yaml
  EXPECT_DOUBLE_EQ(info.K[5], 218.7);
  // camera_info carries its image's stamp.
  bool matched = false;
  for (const auto& i : g_bottom_info.copy())
  {
    matched = matched || i.first->header.stamp == images.back().first->header.stamp;
  }
  EXPECT_TRUE(matched);

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  geometry_msgs::TransformStamped t;
  ASSERT_NO_THROW(t = buffer.lookupTransform("base_link", "bottom_camera", ros::Time(0), ros::Duration(5.0)));
  EXPECT_NEAR(t.transform.translation.z, -0.03, 1e-9);  // config/frames.yaml
  EXPECT_NEAR(t.transform.rotation.x, 0.7071067811865476, 1e-9);
  EXPECT_NEAR(t.transform.rotation.y, -0.7071067811865476, 1e-9);
  ASSERT_NO_THROW(t = buffer.lookupTransform("base_link", "front_camera", ros::Time(0), ros::Duration(5.0)));
  EXPECT_NEAR(t.transform.translation.x, 0.21, 1e-9);
  ASSERT_NO_THROW(t = buffer.lookupTransform("base_link", "sonar_link", ros::Time(0), ros::Duration(5.0)));
  EXPECT_NEAR(t.transform.rotation.w, 0.7071067811865476, 1e-9);

  // Toggle to the front camera: images switch topic once the drone has acknowledged.
  ros::ServiceClient toggle = g_nh->serviceClient<std_srvs::Empty>("ardrone/togglecam");
  std_srvs::Empty e;
  ASSERT_TRUE(toggle.call(e));
  ASSERT_TRUE(waitFor([] { return g_front.size() >= 3; }, 10.0));
  EXPECT_EQ(g_front.last()->header.frame_id, "front_camera");
  ASSERT_TRUE(waitFor([] { return g_front_info.size() >= 1; }, 5.0));
  EXPECT_DOUBLE_EQ(g_front_info.last()->K[0], 569.9);  // ardrone2_front.yaml
  const auto c = g_peer->configs();
  EXPECT_EQ(c.back(), (std::pair<std::string, std::string>{"video:video_channel", "0"}));
}

TEST(Driver, D_CmdVelToPcmdHoverAndCommands)
{
  ros::Publisher cmd = g_nh->advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return cmd.getNumSubscribers() > 0; }, 5.0));
  geometry_msgs::Twist t;
  t.linear.x = 0.5;
  t.linear.y = -0.25;
  t.angular.z = 1.0;
  // roll = -linear.y = 0.25, pitch = -linear.x = -0.5, gaz 0, yaw = -angular.z = -1 (as float bits).
  const std::string motion = "1,1048576000,-1090519040,0,-1082130432";
  const double start = wallNow();
  auto moving = [&]
  {
    size_t n = 0;
    for (const SeenCommand& s : g_peer->commands("PCMD", start))
    {
      n += pcmdArgs(s.cmd) == motion ? 1 : 0;
    }
    return n;
  };
  // cmd_vel for 0.5 s, and on until the drone has seen more than 5 motion PCMDs (the driver sends one
  // every at_period_s: a loaded machine delays them, which a fixed window counted as missing).
  publishFor(cmd, t, 0.5);
  for (int i = 0; i < 200 && moving() <= 5u; ++i)
  {
    publishFor(cmd, t, 0.05);
  }
  const double stopped = wallNow();
  EXPECT_GT(moving(), 5u);
  // No cmd_vel for cmd_vel_timeout_s (0.5 s) -> hover.
  ros::WallDuration(1.0).sleep();
  const auto after = g_peer->commands("PCMD", stopped + 0.75);
  ASSERT_FALSE(after.empty());
  for (const SeenCommand& s : after)
  {
    EXPECT_EQ(pcmdArgs(s.cmd), "0,0,0,0,0");
  }
  // The hover rule: an all-zero Twist hovers at once; a non-zero angular.x means zero tilt, no hover.
  geometry_msgs::Twist zero;
  zero.angular.x = 1.0;
  const double t2 = wallNow();
  publishFor(cmd, zero, 0.3);
  bool no_hover = false;
  for (const SeenCommand& s : g_peer->commands("PCMD", t2))
  {
    no_hover = no_hover || pcmdArgs(s.cmd) == "1,0,0,0,0";
  }
  EXPECT_TRUE(no_hover);
  const double t3 = wallNow();
  publishFor(cmd, geometry_msgs::Twist(), 0.3);
  const auto hovering = g_peer->commands("PCMD", t3 + 0.1);
  ASSERT_FALSE(hovering.empty());
  EXPECT_EQ(pcmdArgs(hovering.back().cmd), "0,0,0,0,0");

  // Take off, land, emergency toggle: the REF words of docs/PROTOCOL.md §2.2.
  ros::Publisher takeoff = g_nh->advertise<std_msgs::Empty>("ardrone/takeoff", 1, true);
  ros::Publisher land = g_nh->advertise<std_msgs::Empty>("ardrone/land", 1, true);
  ros::Publisher reset = g_nh->advertise<std_msgs::Empty>("ardrone/reset", 1, true);
  const auto refSince = [](double since, const std::string& value)
  {
    for (const SeenCommand& s : g_peer->commands("REF", since))
    {
      if (s.cmd.args[0].text == value)
      {
        return true;
      }
    }
    return false;
  };
  const double t4 = wallNow();
  takeoff.publish(std_msgs::Empty());
  EXPECT_TRUE(waitFor([&] { return refSince(t4, "290718208"); }, 5.0));
  const double t5 = wallNow();
  land.publish(std_msgs::Empty());
  EXPECT_TRUE(waitFor([&] { return refSince(t5, "290717696"); }, 5.0));
  const double t6 = wallNow();
  reset.publish(std_msgs::Empty());
  EXPECT_TRUE(waitFor([&] { return refSince(t6, "290717952"); }, 5.0));
  // The keep-alive: every datagram carried REF and PCMD, within 1024 bytes.
  EXPECT_TRUE(g_peer->everyDatagramKeepsAlive());
  EXPECT_GT(g_peer->datagrams(), 20);
}

TEST(Driver, E_ServicesOnTheWire)
{
  ros::ServiceClient led = g_nh->serviceClient<ardrone_msgs::LedAnim>("ardrone/setledanimation");
  ros::ServiceClient anim = g_nh->serviceClient<ardrone_msgs::FlightAnim>("ardrone/setflightanimation");
  ros::ServiceClient trim = g_nh->serviceClient<std_srvs::Empty>("ardrone/flattrim");
  ros::ServiceClient channel = g_nh->serviceClient<ardrone_msgs::CamSelect>("ardrone/setcamchannel");
  ardrone_msgs::LedAnim l;
  l.request.type = 11;  // LEFT_GREEN_RIGHT_RED -> SDK id 18
  l.request.freq = 2.0f;
  l.request.duration = 3;
  ASSERT_TRUE(led.call(l));
  EXPECT_TRUE(l.response.result);
  ASSERT_TRUE(waitFor([] { return !g_peer->commands("LED").empty(); }, 5.0));
  EXPECT_EQ(pcmdArgs(g_peer->commands("LED").back().cmd), "18,1073741824,3");

  std_srvs::Empty e;
  ASSERT_TRUE(waitFor([] { return g_peer->onTheGround(); }, 20.0)) << "flat trim is for the ground";
  ros::WallDuration(0.1).sleep();  // the driver sees the state word in the next navdata packets
  ASSERT_TRUE(trim.call(e));
  ASSERT_TRUE(waitFor([] { return !g_peer->commands("FTRIM").empty(); }, 5.0));

  ardrone_msgs::FlightAnim a;
  a.request.type = 16;  // FLIP_AHEAD, default duration 15 ms
  a.request.duration = 0;
  ASSERT_TRUE(anim.call(a));
  EXPECT_TRUE(a.response.result);
  ASSERT_TRUE(waitFor(
      []
      {
        const auto c = g_peer->configs();
        return std::find(c.begin(), c.end(),
                         std::make_pair(std::string("control:flight_anim"), std::string("16,15"))) != c.end();
      },
      5.0));
  a.request.type = 25;
  ASSERT_TRUE(anim.call(a));
  EXPECT_FALSE(a.response.result);

  ardrone_msgs::CamSelect s;
  s.request.channel = 1;
  ASSERT_TRUE(channel.call(s));
  EXPECT_TRUE(s.response.result);
  ASSERT_TRUE(waitFor(
      []
      {
        const auto c = g_peer->configs();
        return c.back() == std::make_pair(std::string("video:video_channel"), std::string("1"));
      },
      5.0));
  g_bottom.clear();
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 3; }, 10.0));
}

TEST(Driver, F_ForeignSourcesIgnored)
{
  // The same packets from another port and from another address (the emulator's fault injection):
  // never published.
  using Source = ardrone_emulator::NavdataFaults::ForeignSource;
  g_navdata.clear();
  for (int i = 0; i < 50; ++i)
  {
    const std::vector<uint8_t> p = EmulatedDrone::foreignPacket(g_peer->sequence() + 100000 + i);
    EXPECT_TRUE(g_peer->faults().sendForeign(p, Source::kOtherPort));
    EXPECT_TRUE(g_peer->faults().sendForeign(p, Source::kOtherAddress));
    ros::WallDuration(0.01).sleep();
  }
  // The drone's own navdata kept flowing: 20 of them, waited for (a loaded machine delays them, it does
  // not stop them), then every one published since the flood began is checked.
  ASSERT_TRUE(waitFor([] { return g_navdata.size() > 20; }, 10.0)) << g_navdata.size() << " navdata";
  ros::WallDuration(0.3).sleep();
  const auto msgs = g_navdata.copy();
  for (const auto& m : msgs)
  {
    EXPECT_FLOAT_EQ(m.first->battery_percent, 73.0f);
  }
  std::map<std::string, std::string> values;
  ASSERT_TRUE(waitFor(
      [&]
      {
        values.clear();
        lastLinkLevel(nullptr, &values);
        return values.count("foreign datagrams ignored") && std::stoi(values["foreign datagrams ignored"]) >= 100;
      },
      5.0));
}

TEST(Driver, G_LinkLostDiagnosticsAndReconnect)
{
  ros::Publisher cmd = g_nh->advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return cmd.getNumSubscribers() > 0; }, 5.0));
  ASSERT_EQ(lastLinkLevel(), diagnostic_msgs::DiagnosticStatus::OK);
  const int connections = g_peer->videoConnections();
  const int triggers = g_peer->triggers();
  g_diagnostics.clear();
  g_peer->setNavdataPaused(true);
  const double stopped = wallNow();
  // Diagnostics say ERROR within 1 s.
  double error_at = 0.0;
  ASSERT_TRUE(waitFor(
      [&]
      {
        for (const auto& d : g_diagnostics.copy())
        {
          if (diagLevel(*d.first, "link") == diagnostic_msgs::DiagnosticStatus::ERROR)
          {
            error_at = d.second;
            return true;
          }
        }
        return false;
      },
      3.0));
  EXPECT_LE(error_at - stopped, 1.0);
  std::string message;
  lastLinkLevel(&message);
  EXPECT_NE(message.find("lost"), std::string::npos) << message;
  // While lost the driver keeps re-sending the navdata trigger and drops the video connection.
  ros::WallDuration(0.8).sleep();
  EXPECT_TRUE(waitFor([&] { return g_peer->triggers() - triggers >= 2; }, 5.0)) << g_peer->triggers() - triggers;
  // A motion command sent during the loss must not be replayed when the link returns.
  geometry_msgs::Twist t;
  t.linear.x = 0.3;
  cmd.publish(t);
  ros::WallDuration(0.1).sleep();
  const double resumed = wallNow();
  g_peer->setNavdataPaused(false);
  ASSERT_TRUE(waitFor([] { return lastLinkLevel() == diagnostic_msgs::DiagnosticStatus::OK; }, 5.0));
  ros::WallDuration(0.3).sleep();
  const auto after = g_peer->commands("PCMD", resumed + 0.05);
  ASSERT_FALSE(after.empty());
  for (const SeenCommand& s : after)
  {
    EXPECT_EQ(pcmdArgs(s.cmd), "0,0,0,0,0") << "stale motion command sent after the reconnection";
  }
  // A fresh command moves again.
  const double fresh = wallNow();
  publishFor(cmd, t, 0.3);
  bool moved = false;
  for (const SeenCommand& s : g_peer->commands("PCMD", fresh))
  {
    moved = moved || pcmdArgs(s.cmd) == "1,0," + std::to_string(ardrone_protocol::floatAsInt32(-0.3f)) + ",0,0";
  }
  EXPECT_TRUE(moved);
  // The video stream was reconnected and images flow again.
  ASSERT_TRUE(waitFor([&] { return g_peer->videoConnections() > connections; }, 10.0));
  g_bottom.clear();
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 3; }, 10.0));
}

TEST(Driver, H_DroneRebootReconfigures)
{
  const auto count = []
  {
    const auto c = g_peer->configs();
    return std::count_if(c.begin(), c.end(), [](const auto& kv) { return kv.first == "general:navdata_demo"; });
  };
  const auto before = count();
  g_navdata.clear();
  g_peer->reboot();
  ASSERT_TRUE(waitFor([&] { return count() > before; }, 10.0));
  // Bootstrap packets (header only) were published as such, then full navdata again. (Packets
  // sent before the reboot may still arrive first.)
  const auto firstBootstrap = [](const std::vector<std::pair<ardrone_msgs::Navdata::ConstPtr, double>>& m)
  { return std::find_if(m.begin(), m.end(), [](const auto& x) { return x.first->navdata_bootstrap; }); };
  ASSERT_TRUE(waitFor(
      [&]
      {
        const auto m = g_navdata.copy();
        const auto b = firstBootstrap(m);
        return b != m.end() && !m.back().first->navdata_bootstrap;
      },
      10.0));
  const auto msgs = g_navdata.copy();
  const auto b = firstBootstrap(msgs);
  EXPECT_EQ(b->first->sequence, 1u);  // the restarted counter was accepted
  EXPECT_EQ(b->first->options_present, 0u);
  EXPECT_FLOAT_EQ(msgs.back().first->battery_percent, 73.0f);
  ASSERT_TRUE(waitFor([] { return lastLinkLevel() == diagnostic_msgs::DiagnosticStatus::OK; }, 15.0));
}

}  // namespace
}  // namespace ardrone_driver

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "driver_rostest");
  ros::NodeHandle nh;
  ardrone_driver::g_nh = &nh;
  ardrone_driver::EmulatedDrone drone{ardrone_driver::PeerConfig{}};
  // The AR.Drone 1.0 of model1/ardrone_driver (driver.test passes it these ports), every fourth UVLC
  // datagram garbage from the start.
  ardrone_driver::PeerConfig config1;
  config1.model = 1;
  config1.navdata_port = 47654;
  config1.at_port = 47656;
  config1.video_port = 47655;
  config1.control_port = 47659;
  ardrone_driver::EmulatedDrone drone1{config1};
  drone1.videoFaults().replaceEvery(4, std::vector<uint8_t>(1000, 0x5A));
  drone.start();
  drone1.start();
  ardrone_driver::g_peer = &drone;
  ardrone_driver::g_peer1 = &drone1;
  ardrone_driver::subscribeAll(nh);
  ardrone_driver::g_driver1.subscribe(nh, "model1/");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  drone1.stop();
  drone.stop();
  return result;
}
