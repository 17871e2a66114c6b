// rostest of ardrone_ekf_node's contract, on sim time driven by this test: it publishes /clock and
// synthetic /ardrone/imu, /ardrone/velocity, /ardrone/sonar and /localizer/pose with known answers,
// then checks /ardrone_ekf/odometry, tf map -> odom -> base_link, the services and /diagnostics.
// The tests run in order on one simulated flight (gtest keeps declaration order).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include <ardrone_msgs/SetPose.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

namespace
{
constexpr double kDt = 0.005;                     // 200 Hz imu and velocity
constexpr int kSonarEvery = 8;                    // 25 Hz sonar
constexpr double kYaw = 0.5;                      // map yaw of the flight (rad)
constexpr double kOnboardOrigin = 1.2;            // onboard yaw minus map yaw (rad)
constexpr double kZ = 0.8;                        // altitude (m)
const double kInitial[4] = {1.0, 2.0, 0.8, 0.5};  // the launch file's initial pose

geometry_msgs::Quaternion yawQuaternion(double yaw)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// The simulated world and the node's outputs.
class Harness
{
public:
  Harness() : listener_(buffer_, nh_)
  {
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("/ardrone/imu", 100);
    vel_pub_ = nh_.advertise<geometry_msgs::TwistWithCovarianceStamped>("/ardrone/velocity", 100);
    sonar_pub_ = nh_.advertise<sensor_msgs::Range>("/ardrone/sonar", 20);
    pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("/localizer/pose", 10);
    odom_sub_ = nh_.subscribe("/ardrone_ekf/odometry", 1000, &Harness::odomCallback, this);
    surface_sub_ = nh_.subscribe("/ardrone_ekf/surface_height", 100, &Harness::surfaceCallback, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 100, &Harness::diagCallback, this);
    geometry_msgs::TransformStamped mount;
    mount.header.frame_id = "base_link";
    mount.child_frame_id = "sonar_link";
    mount.transform.translation.z = -0.03;
    mount.transform.rotation.y = std::sqrt(0.5);
    mount.transform.rotation.w = std::sqrt(0.5);
    static_broadcaster_.sendTransform(mount);
    position_[0] = kInitial[0];
    position_[1] = kInitial[1];
  }

  bool waitForNode()
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    while (ros::WallTime::now() < deadline)
    {
      publishClock();
      if (imu_pub_.getNumSubscribers() > 0 && vel_pub_.getNumSubscribers() > 0 && sonar_pub_.getNumSubscribers() > 0 &&
          pose_pub_.getNumSubscribers() > 0 && odom_sub_.getNumPublishers() > 0)
      {
        return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

  // Flies `steps` samples with the heading-frame forward speed given by speed(t), publishing every input.
  template <class Speed>
  void fly(int steps, Speed&& speed)
  {
    for (int i = 0; i < steps; ++i)
    {
      const double v_prev = speed_;
      t_ += kDt;
      speed_ = speed(t_);
      const double ds = 0.5 * (v_prev + speed_) * kDt;
      position_[0] += ds * std::cos(kYaw);
      position_[1] += ds * std::sin(kYaw);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        expected_[key(t_)] = {position_[0], position_[1]};
      }
      publishClock();
      publishSensors(speed_, nan_velocity_next_);
      nan_velocity_next_ = false;
      ros::WallDuration(0.0015).sleep();
    }
  }

  void publishClock()
  {
    rosgraph_msgs::Clock c;
    c.clock.fromSec(t_);
    clock_pub_.publish(c);
  }

  void publishSensors(double speed, bool nan_velocity)
  {
    ros::Time stamp;
    stamp.fromSec(t_);
    sensor_msgs::Imu imu;
    imu.header.stamp = stamp;
    imu.header.frame_id = "base_link";
    imu.orientation = yawQuaternion(kYaw + kOnboardOrigin);
    imu.orientation_covariance = {1e-6, 0, 0, 0, 1e-6, 0, 0, 0, 1e-6};
    imu.angular_velocity_covariance = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};
    imu.linear_acceleration.z = 9.80665;
    imu_pub_.publish(imu);
    geometry_msgs::TwistWithCovarianceStamped vel;
    vel.header.stamp = stamp;
    vel.header.frame_id = "base_link";
    vel.twist.twist.linear.x = nan_velocity ? std::nan("") : speed;
    for (int i = 0; i < 3; ++i)
    {
      vel.twist.covariance[7 * i] = 4e-4;
    }
    vel_pub_.publish(vel);
    if (++sonar_count_ % kSonarEvery == 0)
    {
      sensor_msgs::Range r;
      r.header.stamp = stamp;
      r.header.frame_id = "sonar_link";
      r.min_range = 0.05;
      r.max_range = 6.0;
      r.range = kZ - 0.03;
      sonar_pub_.publish(r);
    }
  }

  void publishFix(double stamp_s, double x, double y, double yaw, double sigma_xy)
  {
    geometry_msgs::PoseWithCovarianceStamped fix;
    fix.header.stamp.fromSec(stamp_s);
    fix.header.frame_id = "map";
    fix.pose.pose.position.x = x;
    fix.pose.pose.position.y = y;
    fix.pose.pose.position.z = kZ;
    fix.pose.pose.orientation = yawQuaternion(yaw);
    fix.pose.covariance[0] = fix.pose.covariance[7] = sigma_xy * sigma_xy;
    fix.pose.covariance[14] = fix.pose.covariance[21] = fix.pose.covariance[28] = 1e6;
    fix.pose.covariance[35] = 0.02 * 0.02;
    pose_pub_.publish(fix);
  }

  // Waits (wall time) for the odometry of stamp t.
  bool waitForOdometry(double t, nav_msgs::Odometry* out)
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (ros::WallTime::now() < deadline)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = odometry_.find(key(t));
        if (it != odometry_.end())
        {
          *out = it->second;
          return true;
        }
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  // Largest horizontal distance between odometry and the integrated path over stamps in [t0, t1].
  double maxPathError(double t0, double t1, double dx, double dy, int* count)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    double worst = 0.0;
    *count = 0;
    for (auto it = odometry_.lower_bound(key(t0)); it != odometry_.end() && it->first <= key(t1); ++it)
    {
      auto e = expected_.find(it->first);
      if (e == expected_.end())
      {
        continue;
      }
      const auto& p = it->second.pose.pose.position;
      worst = std::max(worst, std::hypot(p.x - e->second.first - dx, p.y - e->second.second - dy));
      ++*count;
    }
    return worst;
  }

  bool lookup(const std::string& parent, const std::string& child, double t, geometry_msgs::TransformStamped* out)
  {
    ros::Time stamp;
    stamp.fromSec(t);
    try
    {
      *out = buffer_.lookupTransform(parent, child, stamp, ros::Duration(5.0));
      return true;
    }
    catch (const tf2::TransformException& e)
    {
      ADD_FAILURE() << "tf " << parent << " -> " << child << " at " << t << ": " << e.what();
      return false;
    }
  }

  // Value of `key` in the newest /diagnostics status whose name ends with `status`.
  std::string diagnostic(const std::string& status, const std::string& key)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = diagnostics_.find(status);
    if (it == diagnostics_.end())
    {
      return "";
    }
    for (const auto& kv : it->second.values)
    {
      if (kv.key == key)
      {
        return kv.value;
      }
    }
    return "";
  }

  // Lets the node's 1 Hz diagnostics run over fresh data: flies on (hovering) until a new report comes.
  void flyUntilDiagnostics(double speed)
  {
    size_t before;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      before = diagnostic_reports_;
    }
    for (int i = 0; i < 2000; ++i)
    {
      fly(1, [speed](double) { return speed; });
      std::lock_guard<std::mutex> lock(mutex_);
      if (diagnostic_reports_ > before + 1)
      {
        return;
      }
    }
  }

  double surfaceZ()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return surface_z_;
  }

  void shiftExpected(double x, double y)
  {
    position_[0] = x;
    position_[1] = y;
  }

  void jumpBack(double seconds)
  {
    t_ -= seconds;
    std::lock_guard<std::mutex> lock(mutex_);
    odometry_.clear();
    expected_.clear();
  }

  double t_ = 100.0;
  double speed_ = 0.0;
  bool nan_velocity_next_ = false;
  ros::NodeHandle nh_;

private:
  static int64_t key(double t)
  {
    return std::llround(t / kDt);
  }

  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    odometry_[key(msg->header.stamp.toSec())] = *msg;
  }

  void surfaceCallback(const geometry_msgs::PointStamped::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    surface_z_ = msg->point.z;
  }

  void diagCallback(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : msg->status)
    {
      const auto colon = s.name.find(": ");
      diagnostics_[colon == std::string::npos ? s.name : s.name.substr(colon + 2)] = s;
    }
    ++diagnostic_reports_;
  }

  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  ros::Publisher clock_pub_, imu_pub_, vel_pub_, sonar_pub_, pose_pub_;
  ros::Subscriber odom_sub_, surface_sub_, diag_sub_;
  std::mutex mutex_;
  std::map<int64_t, nav_msgs::Odometry> odometry_;
  std::map<int64_t, std::pair<double, double>> expected_;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics_;
  size_t diagnostic_reports_ = 0;
  double surface_z_ = std::nan("");
  double position_[2] = {0.0, 0.0};
  int sonar_count_ = 0;
};

Harness* harness = nullptr;

// Forward speed: at rest until 101 s, a smooth ramp to 0.5 m/s over 2 s, then constant.
double rampSpeed(double t)
{
  const double u = std::min(1.0, std::max(0.0, (t - 101.0) / 2.0));
  return 0.5 * 0.5 * (1.0 - std::cos(M_PI * u));
}
}  // namespace

TEST(NodeContract, DeadReckoningOdometryFollowsTheIntegratedVelocity)
{
  ASSERT_TRUE(harness->waitForNode());
  harness->fly(1000, rampSpeed);  // 100.005 .. 105.0 s
  nav_msgs::Odometry odom;
  ASSERT_TRUE(harness->waitForOdometry(harness->t_, &odom));
  EXPECT_EQ(odom.header.frame_id, "map");
  EXPECT_EQ(odom.child_frame_id, "base_link");
  int n = 0;
  const double worst = harness->maxPathError(100.2, 105.0, 0.0, 0.0, &n);
  EXPECT_GT(n, 900);
  EXPECT_LT(worst, 0.01) << "odometry leaves the integrated path by " << worst << " m";
  EXPECT_NEAR(odom.pose.pose.position.z, kZ, 0.01);
  EXPECT_NEAR(yawOf(odom.pose.pose.orientation), kYaw, 1e-3);
  // Twist in base_link: forward 0.5 m/s.
  EXPECT_NEAR(odom.twist.twist.linear.x, 0.5, 0.01);
  EXPECT_NEAR(odom.twist.twist.linear.y, 0.0, 0.01);
  EXPECT_GT(odom.pose.covariance[0], 0.0);
  EXPECT_NEAR(harness->surfaceZ(), 0.0, 0.005);
  // Without fixes map -> odom is the identity.
  geometry_msgs::TransformStamped map_odom;
  ASSERT_TRUE(harness->lookup("map", "odom", harness->t_, &map_odom));
  EXPECT_NEAR(map_odom.transform.translation.x, 0.0, 1e-6);
  EXPECT_NEAR(map_odom.transform.translation.y, 0.0, 1e-6);
}

TEST(NodeContract, LateFixMovesMapToOdomNotOdomToBaseLink)
{
  // The map filter was 0.3 m / -0.2 m off (a fix says so, about the drone 150 ms ago).
  const double dx = 0.3, dy = -0.2;
  const double t_fix = harness->t_ - 0.150;
  nav_msgs::Odometry then;
  ASSERT_TRUE(harness->waitForOdometry(t_fix, &then));
  // The integrated path at t_fix = odometry there (checked above, within 1 cm); the fix adds the offset.
  harness->publishFix(t_fix, then.pose.pose.position.x + dx, then.pose.pose.position.y + dy, kYaw, 0.01);
  const double t_before = harness->t_;
  harness->fly(200, rampSpeed);
  int n = 0;
  const double worst = harness->maxPathError(t_before + 0.2, harness->t_, dx, dy, &n);
  EXPECT_GT(n, 150);
  EXPECT_LT(worst, 0.02) << "after the fix the odometry should be the path shifted by (0.3, -0.2)";
  // map -> odom took the correction...
  geometry_msgs::TransformStamped map_odom, odom_base, map_base;
  ASSERT_TRUE(harness->lookup("map", "odom", harness->t_, &map_odom));
  EXPECT_NEAR(map_odom.transform.translation.x, dx, 0.02);
  EXPECT_NEAR(map_odom.transform.translation.y, dy, 0.02);
  // ...and map -> odom -> base_link is the odometry pose.
  nav_msgs::Odometry now;
  ASSERT_TRUE(harness->waitForOdometry(harness->t_, &now));
  ASSERT_TRUE(harness->lookup("map", "base_link", harness->t_, &map_base));
  EXPECT_NEAR(map_base.transform.translation.x, now.pose.pose.position.x, 1e-6);
  EXPECT_NEAR(map_base.transform.translation.y, now.pose.pose.position.y, 1e-6);
  EXPECT_NEAR(map_base.transform.translation.z, now.pose.pose.position.z, 1e-6);
  EXPECT_NEAR(yawOf(map_base.transform.rotation), yawOf(now.pose.pose.orientation), 1e-6);
  // odom -> base_link never jumped: consecutive 5 ms steps are 2.5 mm at 0.5 m/s.
  double max_step = 0.0;
  geometry_msgs::TransformStamped prev;
  ASSERT_TRUE(harness->lookup("odom", "base_link", t_before - 0.05, &prev));
  for (double t = t_before - 0.05 + kDt; t <= t_before + 0.5; t += kDt)
  {
    ASSERT_TRUE(harness->lookup("odom", "base_link", t, &odom_base));
    max_step = std::max(max_step, std::hypot(odom_base.transform.translation.x - prev.transform.translation.x,
                                             odom_base.transform.translation.y - prev.transform.translation.y));
    prev = odom_base;
  }
  EXPECT_LT(max_step, 0.0035) << "odom -> base_link jumped by " << max_step << " m";
  EXPECT_GT(max_step, 0.0015);
}

TEST(NodeContract, OutlierAndNanAreCountedOnDiagnostics)
{
  nav_msgs::Odometry then;
  const double t_fix = harness->t_ - 0.1;
  ASSERT_TRUE(harness->waitForOdometry(t_fix, &then));
  harness->publishFix(t_fix, then.pose.pose.position.x + 5.0, then.pose.pose.position.y, kYaw, 0.01);
  harness->nan_velocity_next_ = true;
  harness->flyUntilDiagnostics(0.5);
  harness->flyUntilDiagnostics(0.5);
  EXPECT_EQ(harness->diagnostic("localizer pose", "received"), "2");
  EXPECT_EQ(harness->diagnostic("localizer pose", "applied late"), "1");
  EXPECT_EQ(harness->diagnostic("localizer pose", "rejected"), "1");
  EXPECT_EQ(harness->diagnostic("velocity", "invalid"), "1");
  EXPECT_EQ(harness->diagnostic("velocity", "rejected"), "0");
  const double rate = std::atof(harness->diagnostic("velocity", "rate (Hz)").c_str());
  EXPECT_NEAR(rate, 200.0, 20.0);  // per second of sim time
  EXPECT_EQ(harness->diagnostic("filter", "time-jump resets"), "0");
}

TEST(NodeContract, ResetAndSetPoseServices)
{
  // Slow down to a hover first, so the reset state (at rest) matches the measurements.
  const double t_stop = harness->t_;
  harness->fly(600,
               [t_stop](double t)
               {
                 const double u = std::min(1.0, std::max(0.0, (t - t_stop) / 2.0));
                 return 0.5 * 0.5 * (1.0 + std::cos(M_PI * u));
               });
  std_srvs::Empty reset;
  ASSERT_TRUE(ros::service::waitForService("/ardrone_ekf/reset", ros::Duration(5.0)));
  ASSERT_TRUE(ros::service::call("/ardrone_ekf/reset", reset));
  harness->fly(20, [](double) { return 0.0; });
  nav_msgs::Odometry odom;
  ASSERT_TRUE(harness->waitForOdometry(harness->t_, &odom));
  EXPECT_NEAR(odom.pose.pose.position.x, kInitial[0], 0.005);
  EXPECT_NEAR(odom.pose.pose.position.y, kInitial[1], 0.005);
  EXPECT_NEAR(odom.pose.pose.position.z, kInitial[2], 0.005);
  EXPECT_NEAR(yawOf(odom.pose.pose.orientation), kInitial[3], 1e-3);

  ardrone_msgs::SetPose set_pose;
  set_pose.request.pose.header.frame_id = "map";
  set_pose.request.pose.header.stamp.fromSec(harness->t_);
  set_pose.request.pose.pose.pose.position.x = -1.0;
  set_pose.request.pose.pose.pose.position.y = 3.0;
  set_pose.request.pose.pose.pose.position.z = kZ;
  set_pose.request.pose.pose.pose.orientation = yawQuaternion(-2.0);
  ASSERT_TRUE(ros::service::call("/ardrone_ekf/set_pose", set_pose));
  EXPECT_TRUE(set_pose.response.success) << set_pose.response.message;
  harness->fly(20, [](double) { return 0.0; });
  ASSERT_TRUE(harness->waitForOdometry(harness->t_, &odom));
  EXPECT_NEAR(odom.pose.pose.position.x, -1.0, 0.005);
  EXPECT_NEAR(odom.pose.pose.position.y, 3.0, 0.005);
  EXPECT_NEAR(yawOf(odom.pose.pose.orientation), -2.0, 1e-3);
  // tf still composes to the odometry pose (map -> odom took the jump).
  geometry_msgs::TransformStamped map_base;
  ASSERT_TRUE(harness->lookup("map", "base_link", harness->t_, &map_base));
  EXPECT_NEAR(map_base.transform.translation.x, -1.0, 0.005);
  EXPECT_NEAR(yawOf(map_base.transform.rotation), -2.0, 1e-3);

  // A pose in another frame is refused with a message.
  set_pose.request.pose.header.frame_id = "odom";
  ASSERT_TRUE(ros::service::call("/ardrone_ekf/set_pose", set_pose));
  EXPECT_FALSE(set_pose.response.success);
  EXPECT_NE(set_pose.response.message.find("map"), std::string::npos);
}

TEST(NodeContract, TimeGoingBackwardsResetsTheFilter)
{
  // rosbag play -l: clock and stamps restart 30 s earlier.
  harness->jumpBack(30.0);
  harness->fly(40, [](double) { return 0.0; });
  nav_msgs::Odometry odom;
  ASSERT_TRUE(harness->waitForOdometry(harness->t_, &odom));
  EXPECT_NEAR(odom.pose.pose.position.x, kInitial[0], 0.005);
  EXPECT_NEAR(odom.pose.pose.position.y, kInitial[1], 0.005);
  harness->flyUntilDiagnostics(0.0);
  EXPECT_EQ(harness->diagnostic("filter", "time-jump resets"), "1");
}

TEST(NodeContract, ConsistentlyRejectedFixesReanchorTheMapFilter)
{
  // After the reset the filter believes the initial pose (sigma 0.5 m here); the localizer keeps saying
  // the (hovering) drone is 3.6 m away, beyond the 5-sigma gate. Three such fixes a second apart
  // re-anchor the map filter.
  const double x = kInitial[0] + 3.0, y = kInitial[1] + 2.0;
  for (int i = 0; i < 3; ++i)
  {
    harness->fly(200, [](double) { return 0.0; });
    harness->publishFix(harness->t_ - 0.1, x, y, kYaw, 0.01);
  }
  harness->fly(40, [](double) { return 0.0; });
  nav_msgs::Odometry odom;
  ASSERT_TRUE(harness->waitForOdometry(harness->t_, &odom));
  EXPECT_NEAR(odom.pose.pose.position.x, x, 0.02);
  EXPECT_NEAR(odom.pose.pose.position.y, y, 0.02);
  EXPECT_NEAR(yawOf(odom.pose.pose.orientation), kYaw, 0.01);
  // The dead-reckoning frame stayed; map -> odom took the 3.6 m.
  geometry_msgs::TransformStamped map_odom, odom_base;
  ASSERT_TRUE(harness->lookup("odom", "base_link", harness->t_, &odom_base));
  EXPECT_NEAR(odom_base.transform.translation.x, kInitial[0], 0.02);
  EXPECT_NEAR(odom_base.transform.translation.y, kInitial[1], 0.02);
  ASSERT_TRUE(harness->lookup("map", "odom", harness->t_, &map_odom));
  EXPECT_NEAR(std::hypot(map_odom.transform.translation.x, map_odom.transform.translation.y), std::hypot(3.0, 2.0),
              0.03);
  harness->flyUntilDiagnostics(0.0);
  EXPECT_EQ(harness->diagnostic("filter", "re-anchored on fixes"), "1");
  EXPECT_EQ(harness->diagnostic("localizer pose", "forced"), "1");
  EXPECT_EQ(harness->diagnostic("localizer pose", "rejected"), "3");  // the outlier above and two of these
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "ekf_node_contract_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Harness h;
  harness = &h;
  const int result = RUN_ALL_TESTS();
  harness = nullptr;
  return result;
}
