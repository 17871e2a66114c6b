#ifndef ARDRONE_DRIVER_ROS_CONVERSIONS_H
#define ARDRONE_DRIVER_ROS_CONVERSIONS_H

#include <array>
#include <string>

#include <ardrone_msgs/Navdata.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/Range.h>

#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_driver
{
// Standard gravity, m/s^2 (phys_accs are in milli-g).
constexpr double kGravity = 9.80665;

// Drone axes (x forward, y right, z down; theta nose-up, psi clockwise) -> REP-103 (x forward,
// y left, z up; counter-clockwise positive): y, z, pitch and yaw change sign, as in ardrone_autonomy.

// Every decoded field in SI units (see ardrone_msgs/Navdata.msg).
ardrone_msgs::Navdata toNavdataMsg(const ardrone_protocol::NavdataPacket& packet, const ros::Time& stamp,
                                   const std::string& frame_id);

// Onboard attitude as orientation (roll, pitch, yaw of the demo block), phys gyros in rad/s and
// phys accels in m/s^2 (REP-103 body axes), covariance = diag(stddev^2). Returns false without a
// demo block. Without phys_measures (demo mode) the rates and accelerations are marked absent
// (covariance[0] = -1).
bool toImuMsg(const ardrone_protocol::NavdataPacket& packet, const ros::Time& stamp, const std::string& frame_id,
              const std::array<double, 3>& orientation_stddev_rad, const std::array<double, 3>& gyro_stddev_rad_s,
              const std::array<double, 3>& accel_stddev_m_s2, sensor_msgs::Imu& out);

// Demo vx, vy, vz in m/s, REP-103. The drone estimates them in its horizontal (heading) frame;
// they are published in base_link as ardrone_autonomy does, exact for a level drone. The angular
// part is unknown: zero with variance 1e6.
bool toVelocityMsg(const ardrone_protocol::NavdataPacket& packet, const ros::Time& stamp, const std::string& frame_id,
                   const std::array<double, 3>& stddev_m_s, geometry_msgs::TwistWithCovarianceStamped& out);

// Raw sonar altitude (altitude block altitude_raw, else raw_measures alt_temp_raw), m.
bool toRangeMsg(const ardrone_protocol::NavdataPacket& packet, const ros::Time& stamp, const std::string& frame_id,
                double field_of_view_rad, double min_range_m, double max_range_m, sensor_msgs::Range& out);

// magneto_raw (mG, body axes) in tesla, REP-103 axes; covariance unknown (zeros). AR.Drone 2.0 only.
bool toMagneticFieldMsg(const ardrone_protocol::NavdataPacket& packet, const ros::Time& stamp,
                        const std::string& frame_id, sensor_msgs::MagneticField& out);

// rgb8 Image; the pixel buffer is moved out of `image` (no copy).
void toImageMsg(DecodedImage& image, const ros::Time& stamp, const std::string& frame_id, sensor_msgs::Image& out);

// The camera_info of an AR.Drone 1.0 view (ardrone_protocol's ardrone1ViewGeometry: the front or
// bottom image of a picture_width x picture_height picture on video channel `channel`) from its
// camera's calibration (`info`, as camera_info_manager loaded it for the full front 320x240 or bottom
// 176x144 image): width and height become the view's, K and P are shifted for a crop (channel 2's
// front, channel 3's bottom) and scaled for a picture-in-picture inset (channel 2's bottom, channel
// 3's front); D and R stay. An uncalibrated info (width or height 0) gets the view's size only.
// Returns false, leaving `info` as it was, when the picture has no such view or the calibration is
// not of the full camera image (a size other than 320x240 / 176x144).
bool toArdrone1ViewCameraInfo(int channel, bool bottom, int picture_width, int picture_height,
                              sensor_msgs::CameraInfo& info);

// Quaternion (x, y, z, w) of REP-103 roll, pitch, yaw (rotation Rz(yaw) Ry(pitch) Rx(roll)).
std::array<double, 4> quaternionFromRpy(double roll, double pitch, double yaw);

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_ROS_CONVERSIONS_H
