#ifndef ARDRONE_EKF_MEASUREMENTS_H
#define ARDRONE_EKF_MEASUREMENTS_H

#include <string>
#include <variant>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ardrone_ekf
{
// The inputs, as the ROS layer hands them over (SI units, REP-103). A covariance that is all zeros or
// has -1 in element (0, 0) is "unknown": the configured sigma is used instead. A diagonal variance at
// or above EkfParams::unused_variance marks that component as not measured.

// Onboard attitude (orientation of base_link in map, with an arbitrary, drifting yaw origin) and gyro.
struct ImuMeasurement
{
  double stamp_s = 0.0;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  // Covariance of roll, pitch, yaw (rad^2).
  Eigen::Matrix3d orientation_cov = Eigen::Matrix3d::Zero();
  // Body rates in base_link (rad/s).
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
};

// Accelerometer: specific force in base_link (m/s^2; reads +g on z at rest).
struct AccelMeasurement
{
  double stamp_s = 0.0;
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

// Onboard (optical-flow) velocity: x forward, y left, z up, in the frame EkfParams::velocity_frame names.
struct VelocityMeasurement
{
  double stamp_s = 0.0;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

// Sonar range along the beam (m) with the valid interval of the sensor.
struct SonarMeasurement
{
  double stamp_s = 0.0;
  double range_m = 0.0;
  double min_range_m = 0.0;
  double max_range_m = 10.0;
};

// Absolute fix of base_link in map at the camera frame's stamp (x, y, yaw are used; z, roll and pitch
// are not). Covariance over (x, y, z, rot x, rot y, rot z) as in geometry_msgs/PoseWithCovariance.
struct PoseMeasurement
{
  double stamp_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
};

using Measurement =
    std::variant<ImuMeasurement, AccelMeasurement, VelocityMeasurement, SonarMeasurement, PoseMeasurement>;

// The input a measurement came from (indexes the statistics).
enum class Input : int
{
  kImu = 0,
  kAccel,
  kVelocity,
  kSonar,
  kPose,
  kCount
};

double stampOf(const Measurement& m);
Input inputOf(const Measurement& m);
// True for the "unknown" covariance of the convention above (all zeros, or -1 in element (0, 0)).
bool isUnknownCovariance(const Eigen::Ref<const Eigen::MatrixXd>& cov);
const char* inputName(Input input);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_MEASUREMENTS_H
