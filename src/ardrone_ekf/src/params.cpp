#include "ardrone_ekf/params.h"

#include "ardrone_common/param_schema.h"
#include "ardrone_common/validation.h"

namespace ardrone_ekf
{
namespace
{
constexpr char kContext[] = "ardrone_ekf parameters";
}  // namespace

void declareParams(ardrone_common::ParamSchema& s, EkfParams& p)
{
  s.add("initial_pose", p.initial_pose).required().unit("m, m, m, rad").doc("x, y, z, yaw of base_link in map");
  s.add("initial_sigma_xy_m", p.initial_sigma_xy_m).unit("m").above(0.0);
  s.add("initial_sigma_z_m", p.initial_sigma_z_m).unit("m").above(0.0);
  s.add("initial_sigma_velocity_mps", p.initial_sigma_velocity_mps).unit("m/s").above(0.0);
  s.add("initial_sigma_accel_mps2", p.initial_sigma_accel_mps2).unit("m/s^2").above(0.0);
  s.add("initial_sigma_tilt_rad", p.initial_sigma_tilt_rad).unit("rad").above(0.0);
  s.add("initial_sigma_yaw_rad", p.initial_sigma_yaw_rad).unit("rad").above(0.0);
  s.add("initial_sigma_surface_m", p.initial_sigma_surface_m).unit("m").above(0.0);
  s.add("jerk_noise_xy_mps3", p.jerk_noise_xy_mps3).unit("m/s^3/sqrt(Hz)").above(0.0).doc("eq. 3 process noise");
  s.add("jerk_noise_z_mps3", p.jerk_noise_z_mps3).unit("m/s^3/sqrt(Hz)").above(0.0);
  s.add("gyro_noise_radps", p.gyro_noise_radps).unit("rad/s/sqrt(Hz)").above(0.0);
  s.add("yaw_offset_drift_radps", p.yaw_offset_drift_radps).unit("rad/sqrt(s)").min(0.0);
  s.add("yaw_drift_rate_sigma_radps", p.yaw_drift_rate_sigma_radps)
      .unit("rad/s")
      .min(0.0)
      .doc("onboard yaw drift rate, Gauss-Markov; 0 = off");
  s.add("yaw_drift_correlation_s", p.yaw_drift_correlation_s).unit("s").above(0.0);
  s.add("surface_drift_mps", p.surface_drift_mps).unit("m/sqrt(s)").min(0.0);
  s.add("velocity_sigma_mps", p.velocity_sigma_mps).unit("m/s").above(0.0);
  s.add("velocity_xy_correlation_s", p.velocity_xy_correlation_s).unit("s").min(0.0).doc("0 = white");
  s.add("velocity_error_state", p.velocity_error_state)
      .doc("true = the correlated velocity error is a Gauss-Markov state pair; false = white-noise inflation");
  s.add("tilt_sigma_rad", p.tilt_sigma_rad).unit("rad").above(0.0);
  s.add("imu_yaw_sigma_rad", p.imu_yaw_sigma_rad).unit("rad").above(0.0);
  s.add("imu_yaw_sigma_from_message", p.imu_yaw_sigma_from_message)
      .doc("false = imu_yaw_sigma_rad, the message's yaw variance ignored (the drift is a state)");
  s.add("accel_sigma_mps2", p.accel_sigma_mps2).unit("m/s^2").above(0.0);
  s.add("sonar_sigma_m", p.sonar_sigma_m).unit("m").above(0.0);
  s.add("pose_sigma_xy_m", p.pose_sigma_xy_m).unit("m").above(0.0);
  s.add("pose_sigma_yaw_rad", p.pose_sigma_yaw_rad).unit("rad").above(0.0);
  s.add("unused_variance", p.unused_variance).above(0.0).doc("a variance at or above it is 'not measured'");
  s.add("fuse_tilt", p.fuse_tilt);
  s.add("fuse_imu_yaw", p.fuse_imu_yaw);
  s.add("fuse_accel", p.fuse_accel);
  s.add("fuse_velocity_z", p.fuse_velocity_z);
  s.add("fuse_pose", p.fuse_pose).doc("false = dead reckoning only");
  s.add("heading_from_motion", p.heading_from_motion)
      .doc("false = heading is a consider state of velocity and accelerometer updates");
  s.add("velocity_frame", p.velocity_frame).oneOf({"heading", "body"});
  for (const auto& gate :
       {std::make_pair("gate_velocity_sigma", &p.gate_velocity_sigma),
        std::make_pair("gate_attitude_sigma", &p.gate_attitude_sigma),
        std::make_pair("gate_accel_sigma", &p.gate_accel_sigma),
        std::make_pair("gate_sonar_sigma", &p.gate_sonar_sigma), std::make_pair("gate_pose_sigma", &p.gate_pose_sigma)})
  {
    s.add(gate.first, *gate.second).unit("sigma").above(0.0).allowInfinite().doc(".inf = no gate");
  }
  s.add("gate_recovery_s", p.gate_recovery_s).unit("s").above(0.0);
  s.add("pose_recovery_fixes", p.pose_recovery_fixes).range(0.0, 20.0).doc("a whole number; 0 = never");
  s.add("pose_recovery_spread_m", p.pose_recovery_spread_m).unit("m").above(0.0);
  s.add("pose_recovery_spread_yaw_rad", p.pose_recovery_spread_yaw_rad).unit("rad").above(0.0);
  s.add("sonar_step_min_m", p.sonar_step_min_m).unit("m").above(0.0);
  s.add("sonar_floor_snap", p.sonar_floor_snap);
  s.add("sonar_mount_xyz_m", p.sonar_mount_xyz_m).unit("m");
  s.add("sonar_mount_xyzw", p.sonar_mount_xyzw).doc("unit quaternion x y z w");
  s.add("sonar_max_tilt_rad", p.sonar_max_tilt_rad).unit("rad").above(0.0).below(1.5);
  s.add("sonar_cone_half_angle_rad", p.sonar_cone_half_angle_rad)
      .unit("rad")
      .min(0.0)
      .below(1.0)
      .doc("0 = pencil beam");
  s.add("history_length_s", p.history_length_s).unit("s").above(0.0).max(60.0).doc("memory grows with it");
  s.add("reset_on_time_jump", p.reset_on_time_jump);
  s.add("max_gap_s", p.max_gap_s).unit("s").above(0.0);
  s.add("gravity_mps2", p.gravity_mps2).unit("m/s^2").above(0.0);
}

void declareParams(ardrone_common::ParamSchema& s, NodeParams& p)
{
  s.add("map_frame", p.map_frame);
  s.add("odom_frame", p.odom_frame);
  s.add("base_frame", p.base_frame);
  s.add("publish_rate_hz", p.publish_rate_hz).unit("Hz").range(0.0, 1000.0).doc("0 = at the velocity rate");
  s.add("publish_tf", p.publish_tf);
  s.add("localization", p.localization).doc("false = no /localizer/pose subscription");
  s.add("sensor_timeout_s", p.sensor_timeout_s).unit("s").above(0.0);
  s.add("pose_timeout_s", p.pose_timeout_s).unit("s").above(0.0);
  s.add("sonar_tf_wait_s", p.sonar_tf_wait_s).unit("s").min(0.0);
}

void EkfParams::validate() const
{
  EkfParams copy = *this;
  ardrone_common::ParamSchema schema(kContext);
  declareParams(schema, copy);
  schema.check();
  ardrone_common::requireWhole("pose_recovery_fixes", pose_recovery_fixes, 0.0, 20.0);
  ardrone_common::requireUnitQuaternion("sonar_mount_xyzw", sonar_mount_xyzw);
}

void NodeParams::validate() const
{
  NodeParams copy = *this;
  ardrone_common::ParamSchema schema(kContext);
  declareParams(schema, copy);
  schema.check();
  ardrone_common::requireFrameId("map_frame", map_frame);
  ardrone_common::requireFrameId("odom_frame", odom_frame);
  ardrone_common::requireFrameId("base_frame", base_frame);
  ardrone_common::require(map_frame != odom_frame && odom_frame != base_frame && map_frame != base_frame,
                          "map_frame, odom_frame and base_frame must differ, got '" + map_frame + "', '" + odom_frame +
                              "', '" + base_frame + "'");
}

}  // namespace ardrone_ekf
