#ifndef ARDRONE_DRIVER_TEST_ROS_ROSTEST_HELPERS_H
#define ARDRONE_DRIVER_TEST_ROS_ROSTEST_HELPERS_H

// What the driver's rostests share: every topic a driver node publishes recorded with its arrival
// time, the diagnostics lookups, bounded waits.
#include <ardrone_msgs/Navdata.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/Range.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace ardrone_driver
{
inline double wallNow()
{
  return ros::WallTime::now().toSec();
}

inline bool waitFor(const std::function<bool()>& done, double timeout_s)
{
  const double end = wallNow() + timeout_s;
  while (wallNow() < end)
  {
    if (done())
    {
      return true;
    }
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

// The ROS side: one topic, each message with its arrival time.
template <class M>
struct Recorder
{
  std::mutex mutex;
  std::vector<std::pair<typename M::ConstPtr, double>> msgs;
  ros::Subscriber sub;

  void subscribe(ros::NodeHandle& nh, const std::string& topic)
  {
    sub = nh.subscribe<M>(topic, 1000,
                          [this](const typename M::ConstPtr& m)
                          {
                            std::lock_guard<std::mutex> lock(mutex);
                            msgs.emplace_back(m, wallNow());
                          });
  }
  size_t size()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return msgs.size();
  }
  std::vector<std::pair<typename M::ConstPtr, double>> copy()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return msgs;
  }
  typename M::ConstPtr last()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return msgs.empty() ? typename M::ConstPtr() : msgs.back().first;
  }
  void clear()
  {
    std::lock_guard<std::mutex> lock(mutex);
    msgs.clear();
  }
};

inline ros::NodeHandle* g_nh = nullptr;

// Every topic one driver node publishes, under its namespace.
struct DriverTopics
{
  Recorder<ardrone_msgs::Navdata> navdata;
  Recorder<sensor_msgs::Imu> imu;
  Recorder<geometry_msgs::TwistWithCovarianceStamped> velocity;
  Recorder<sensor_msgs::Range> sonar;
  Recorder<sensor_msgs::MagneticField> mag;
  Recorder<sensor_msgs::Image> bottom;
  Recorder<sensor_msgs::CameraInfo> bottom_info;
  Recorder<sensor_msgs::Image> front;
  Recorder<sensor_msgs::CameraInfo> front_info;

  // ns: "" for the root namespace, else "model1/" and the like.
  void subscribe(ros::NodeHandle& nh, const std::string& ns)
  {
    navdata.subscribe(nh, ns + "ardrone/navdata");
    imu.subscribe(nh, ns + "ardrone/imu");
    velocity.subscribe(nh, ns + "ardrone/velocity");
    sonar.subscribe(nh, ns + "ardrone/sonar");
    mag.subscribe(nh, ns + "ardrone/mag");
    bottom.subscribe(nh, ns + "ardrone/bottom/image_raw");
    bottom_info.subscribe(nh, ns + "ardrone/bottom/camera_info");
    front.subscribe(nh, ns + "ardrone/front/image_raw");
    front_info.subscribe(nh, ns + "ardrone/front/camera_info");
  }
};

// The driver node in the root namespace (its topics under the names the tests use) and /diagnostics.
inline DriverTopics g_driver;
inline Recorder<ardrone_msgs::Navdata>& g_navdata = g_driver.navdata;
inline Recorder<sensor_msgs::Imu>& g_imu = g_driver.imu;
inline Recorder<geometry_msgs::TwistWithCovarianceStamped>& g_velocity = g_driver.velocity;
inline Recorder<sensor_msgs::Range>& g_sonar = g_driver.sonar;
inline Recorder<sensor_msgs::MagneticField>& g_mag = g_driver.mag;
inline Recorder<sensor_msgs::Image>& g_bottom = g_driver.bottom;
inline Recorder<sensor_msgs::CameraInfo>& g_bottom_info = g_driver.bottom_info;
inline Recorder<sensor_msgs::Image>& g_front = g_driver.front;
inline Recorder<sensor_msgs::CameraInfo>& g_front_info = g_driver.front_info;
inline Recorder<diagnostic_msgs::DiagnosticArray> g_diagnostics;

// Subscribes the root driver's recorders and /diagnostics.
inline void subscribeAll(ros::NodeHandle& nh)
{
  g_driver.subscribe(nh, "");
  g_diagnostics.subscribe(nh, "/diagnostics");
}

// Level and message of diagnostic task `task` of the driver node `node` (its name without the leading
// slash: "ardrone_driver", "model1/ardrone_driver") in one DiagnosticArray, or -1.
inline int diagLevel(const diagnostic_msgs::DiagnosticArray& a, const std::string& task, std::string* message = nullptr,
                     std::map<std::string, std::string>* values = nullptr, const std::string& node = "ardrone_driver")
{
  for (const diagnostic_msgs::DiagnosticStatus& s : a.status)
  {
    if (s.name == node + ": " + task)
    {
      if (message)
      {
        *message = s.message;
      }
      if (values)
      {
        for (const auto& kv : s.values)
        {
          (*values)[kv.key] = kv.value;
        }
      }
      return s.level;
    }
  }
  return -1;
}

inline int lastLinkLevel(std::string* message = nullptr, std::map<std::string, std::string>* values = nullptr,
                         const std::string& node = "ardrone_driver")
{
  const auto all = g_diagnostics.copy();
  for (auto it = all.rbegin(); it != all.rend(); ++it)
  {
    const int level = diagLevel(*it->first, "link", message, values, node);
    if (level >= 0)
    {
      return level;
    }
  }
  return -1;
}

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_TEST_ROS_ROSTEST_HELPERS_H
