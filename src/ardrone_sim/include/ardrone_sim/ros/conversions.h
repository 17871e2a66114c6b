#ifndef ARDRONE_SIM_ROS_CONVERSIONS_H
#define ARDRONE_SIM_ROS_CONVERSIONS_H

#include <string>

#include <ardrone_msgs/Navdata.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/Range.h>

#include "ardrone_sim/camera.h"
#include "ardrone_sim/command.h"
#include "ardrone_sim/motion_model.h"
#include "ardrone_sim/noise.h"
#include "ardrone_sim/sensor_model.h"
#include "ardrone_sim/sonar.h"

namespace ardrone_sim
{
// Frame ids of the suite (docs/ARCHITECTURE.md).
constexpr char kBaseFrame[] = "base_link";
constexpr char kMapFrame[] = "map";
constexpr char kGroundTruthFrame[] = "ground_truth";
constexpr char kBottomCameraFrame[] = "bottom_camera";
constexpr char kFrontCameraFrame[] = "front_camera";
constexpr char kSonarFrame[] = "sonar_link";

// Sim time (s) -> ROS time.
ros::Time toRosTime(double time_s);

// cmd_vel -> PilotCommand with ardrone_autonomy's rules (commandFromTwist).
TwistConversion fromTwistMsg(const geometry_msgs::Twist& twist);

// Every simulated navdata field, SI and REP-103 (ardrone_msgs/Navdata), frame base_link.
ardrone_msgs::NavdataPtr toNavdataMsg(const SensorSample& s, const ros::Time& stamp);

// Onboard attitude, gyro and accelerometer with covariances from the noise model (a tiny
// variance where a noise source is off), frame base_link.
sensor_msgs::ImuPtr toImuMsg(const SensorSample& s, const ros::Time& stamp, const NoiseParams& noise);

// The onboard velocity estimate (horizontal heading frame, reported in base_link as the driver
// does) and the gyro rates, with covariances from the noise model.
geometry_msgs::TwistWithCovarianceStampedPtr toVelocityMsg(const SensorSample& s, const ros::Time& stamp,
                                                           const NoiseParams& noise);

// The sonar echo, frame sonar_link; no echo reads +inf (REP-117).
sensor_msgs::RangePtr toRangeMsg(const SensorSample& s, const ros::Time& stamp, const SonarParams& sonar);

sensor_msgs::MagneticFieldPtr toMagneticFieldMsg(const SensorSample& s, const ros::Time& stamp,
                                                 const NoiseParams& noise);

// Ground truth in map, child base_link, twist in base_link (body frame).
nav_msgs::OdometryPtr toOdometryMsg(const DroneState& truth, const ros::Time& stamp);

// tf parent -> child from a pose of the child in the parent.
geometry_msgs::TransformStamped toTransformMsg(const Eigen::Isometry3d& T_parent_child, const std::string& parent,
                                               const std::string& child, const ros::Time& stamp);

// An rgb8 image (copies the pixels once) and the camera_info of the camera that took it.
sensor_msgs::ImagePtr toImageMsg(const CameraFrame& frame, const std::string& frame_id);
sensor_msgs::CameraInfoPtr toCameraInfoMsg(const visual_map::PinholeCamera& camera, const ros::Time& stamp,
                                           const std::string& frame_id);

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_ROS_CONVERSIONS_H
