#ifndef ARDRONE_DRIVER_TEST_ROS_ROSTEST_HELPERS_H
#define ARDRONE_DRIVER_TEST_ROS_ROSTEST_HELPERS_H

// What the driver's rostests share: every topic the node publishes recorded with its arrival time,
// the diagnostics lookups, bounded waits.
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
inline Recorder<ardrone_msgs::Navdata> g_navdata;
inline Recorder<sensor_msgs::Imu> g_imu;
inline Recorder<geometry_msgs::TwistWithCovarianceStamped> g_velocity;
inline Recorder<sensor_msgs::Range> g_sonar;
inline Recorder<sensor_msgs::MagneticField> g_mag;
inline Recorder<sensor_msgs::Image> g_bottom;
inline Recorder<sensor_msgs::CameraInfo> g_bottom_info;
inline Recorder<sensor_msgs::Image> g_front;
inline Recorder<sensor_msgs::CameraInfo> g_front_info;
inline Recorder<diagnostic_msgs::DiagnosticArray> g_diagnostics;

// Subscribes every recorder to the node's topics.
inline void subscribeAll(ros::NodeHandle& nh)
{
  g_navdata.subscribe(nh, "ardrone/navdata");
  g_imu.subscribe(nh, "ardrone/imu");
  g_velocity.subscribe(nh, "ardrone/velocity");
  g_sonar.subscribe(nh, "ardrone/sonar");
  g_mag.subscribe(nh, "ardrone/mag");
  g_bottom.subscribe(nh, "ardrone/bottom/image_raw");
  g_bottom_info.subscribe(nh, "ardrone/bottom/camera_info");
  g_front.subscribe(nh, "ardrone/front/image_raw");
  g_front_info.subscribe(nh, "ardrone/front/camera_info");
  g_diagnostics.subscribe(nh, "/diagnostics");
}

// Level and message of the driver's diagnostic task `task` in one DiagnosticArray, or -1.
inline int diagLevel(const diagnostic_msgs::DiagnosticArray& a, const std::string& task, std::string* message = nullptr,
                     std::map<std::string, std::string>* values = nullptr)
{
  for (const diagnostic_msgs::DiagnosticStatus& s : a.status)
  {
    const std::string suffix = ": " + task;
    if (s.name.size() >= suffix.size() && s.name.compare(s.name.size() - suffix.size(), suffix.size(), suffix) == 0)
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

inline int lastLinkLevel(std::string* message = nullptr, std::map<std::string, std::string>* values = nullptr)
{
  const auto all = g_diagnostics.copy();
  for (auto it = all.rbegin(); it != all.rend(); ++it)
  {
    const int level = diagLevel(*it->first, "link", message, values);
    if (level >= 0)
    {
      return level;
    }
  }
  return -1;
}

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_TEST_ROS_ROSTEST_HELPERS_H
