#include "ardrone_emulator/navdata_composer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone_emulator
{
namespace
{
using ardrone_protocol::NavdataPacket;

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kRadToMdeg = 1000.0 * kRadToDeg;
constexpr double kTeslaToMilliGauss = 1e7;  // 1 G = 1e-4 T
// Raw sensor words (their scale is not documented; plausible ADC models): a 12-bit accelerometer
// centred at 2048 with 512 LSB per g, the 2000 deg/s gyro range over int16, and the 110 deg/s one.
constexpr double kRawAccCentre = 2048.0;
constexpr double kRawAccLsbPerMg = 0.512;
constexpr double kRawGyroLsbPerDegS = 32768.0 / 2000.0;
constexpr double kRawGyro110LsbPerDegS = 32768.0 / 110.0;

template <class T>
T saturate(double v)
{
  if (!std::isfinite(v))
  {
    return T(0);
  }
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::llround(std::clamp(v, lo, hi)));
}

bool selected(uint32_t options, uint16_t tag)
{
  return (options & kEmulatedNavdataOptions & (1u << tag)) != 0;
}

std::array<float, 3> toFloats(const Eigen::Vector3d& v, double scale)
{
  return {static_cast<float>(v.x() * scale), static_cast<float>(v.y() * scale), static_cast<float>(v.z() * scale)};
}

std::array<float, 9> identity33()
{
  return {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f};
}
}  // namespace

NavdataPacket bootstrapNavdata(uint32_t state, uint32_t sequence)
{
  NavdataPacket p;
  p.state = state;
  p.sequence = sequence;
  p.vision_defined = 0;
  return p;
}

NavdataPacket composeNavdata(const ardrone_sim::SensorSample& s, const ardrone_sim::DroneState& truth,
                             const ardrone_sim::MotionParams& motion, const NavdataContext& c, uint32_t options)
{
  NavdataPacket p;
  p.state = c.state;
  p.sequence = c.sequence;
  p.vision_defined = 1;

  // Drone conventions: theta = pitch positive nose up (REP-103 pitch is positive nose down), phi
  // = roll, psi = yaw positive clockwise seen from above.
  const float theta_mdeg = static_cast<float>(-s.pitch_rad * kRadToMdeg);
  const float phi_mdeg = static_cast<float>(s.roll_rad * kRadToMdeg);
  const float psi_mdeg = static_cast<float>(-s.yaw_rad * kRadToMdeg);
  const int32_t altitude_mm = saturate<int32_t>(s.altitude_m * 1000.0);
  const Eigen::Vector3d v_drone_mm_s = toDroneAxes(s.velocity_mps) * 1000.0;
  const Eigen::Vector3d accel_drone_mg = toDroneAxes(s.linear_acceleration_mps2) * (1000.0 / ardrone_sim::kGravityMps2);
  const Eigen::Vector3d gyro_drone_deg_s = toDroneAxes(s.angular_velocity_radps) * kRadToDeg;
  const int32_t sonar_mm = s.sonar_valid ? saturate<int32_t>(s.sonar_range_m * 1000.0) : 0;
  const bool hover = (c.pcmd.flag & ardrone_protocol::kPcmdProgressive) == 0;

  if (selected(options, ardrone_protocol::kTagDemo))
  {
    ardrone_protocol::NavdataDemo d;
    d.ctrl_state = (static_cast<uint32_t>(s.ctrl_state_major) << 16) | c.ctrl_state_minor;
    d.battery_percent = saturate<uint32_t>(std::clamp(s.battery_percent, 0.0, 100.0));
    d.theta_mdeg = theta_mdeg;
    d.phi_mdeg = phi_mdeg;
    d.psi_mdeg = psi_mdeg;
    d.altitude_mm = altitude_mm;
    d.vx_mm_s = static_cast<float>(v_drone_mm_s.x());
    d.vy_mm_s = static_cast<float>(v_drone_mm_s.y());
    d.vz_mm_s = static_cast<float>(v_drone_mm_s.z());
    d.num_frames = c.video_frame_number;
    d.detection_camera_rot = identity33();
    d.drone_camera_rot = identity33();
    p.demo = d;
  }
  if (selected(options, ardrone_protocol::kTagTime))
  {
    p.time = ardrone_protocol::NavdataTime{s.drone_time_raw};
  }
  if (selected(options, ardrone_protocol::kTagRawMeasures))
  {
    ardrone_protocol::NavdataRawMeasures r;
    for (int i = 0; i < 3; ++i)
    {
      r.raw_accs[i] = saturate<uint16_t>(std::clamp(kRawAccCentre + kRawAccLsbPerMg * accel_drone_mg[i], 0.0, 4095.0));
      r.raw_gyros[i] = saturate<int16_t>(kRawGyroLsbPerDegS * gyro_drone_deg_s[i]);
    }
    r.raw_gyros_110[0] = saturate<int16_t>(kRawGyro110LsbPerDegS * gyro_drone_deg_s.x());
    r.raw_gyros_110[1] = saturate<int16_t>(kRawGyro110LsbPerDegS * gyro_drone_deg_s.y());
    r.vbat_raw_mv = saturate<uint32_t>(s.battery_voltage_v * 1000.0);
    // Only the echo count and the raw altitude have a documented meaning; the echo-curve words
    // stay 0.
    r.nb_echo = s.sonar_valid ? 1 : 0;
    r.sum_echo = s.sonar_valid ? 1 : 0;
    r.alt_temp_raw_mm = sonar_mm;
    p.raw_measures = r;
  }
  if (selected(options, ardrone_protocol::kTagPhysMeasures))
  {
    ardrone_protocol::NavdataPhysMeasures ph;
    // ardrone_driver reads this field as deg C (the real capture shows 45.3 next to the
    // barometer's 43.5 deg C), whatever its name says.
    ph.accs_temp_k = static_cast<float>(s.accelerometer_temperature_k - 273.15);
    ph.phys_accs_mg = toFloats(accel_drone_mg, 1.0);
    ph.phys_gyros_deg_s = toFloats(gyro_drone_deg_s, 1.0);
    p.phys_measures = ph;
  }
  if (selected(options, ardrone_protocol::kTagEulerAngles))
  {
    // The accelerometer's own tilt estimate (REP-103 specific force f): roll = atan2(fy, fz),
    // pitch = atan2(-fx, |f_yz|); reported in the drone's convention.
    const Eigen::Vector3d& f = s.linear_acceleration_mps2;
    const double roll_a = std::atan2(f.y(), f.z());
    const double pitch_a = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
    p.euler_angles = ardrone_protocol::NavdataEulerAngles{static_cast<float>(-pitch_a * kRadToMdeg),
                                                          static_cast<float>(roll_a * kRadToMdeg)};
  }
  if (selected(options, ardrone_protocol::kTagReferences))
  {
    ardrone_protocol::NavdataReferences ref;
    if (!hover)
    {
      ref.ref_theta_mdeg = saturate<int32_t>(c.pcmd.pitch * motion.euler_angle_max_rad * kRadToMdeg);
      ref.ref_phi_mdeg = saturate<int32_t>(c.pcmd.roll * motion.euler_angle_max_rad * kRadToMdeg);
      ref.ref_yaw_mdeg_s = saturate<int32_t>(c.pcmd.yaw * motion.control_yaw_radps * kRadToMdeg);
    }
    ref.ref_psi_mdeg = saturate<int32_t>(psi_mdeg);
    ref.vx_ref = static_cast<float>(truth.target_velocity_mps.x() * 1000.0);
    ref.vy_ref = static_cast<float>(-truth.target_velocity_mps.y() * 1000.0);
    ref.ui_time = static_cast<float>(c.pcmd_time_s);
    ref.ui_theta = c.pcmd.pitch;
    ref.ui_phi = c.pcmd.roll;
    ref.ui_psi = c.pcmd.psi;
    ref.ui_psi_accuracy = c.pcmd.psi_accuracy;
    ref.ui_seq = saturate<int32_t>(c.pcmd_sequence);
    p.references = ref;
  }
  if (selected(options, ardrone_protocol::kTagTrims))
  {
    p.trims = ardrone_protocol::NavdataTrims{};
  }
  if (selected(options, ardrone_protocol::kTagPwm))
  {
    ardrone_protocol::NavdataPwm pwm;
    for (int i = 0; i < 4; ++i)
    {
      pwm.motor[i] = s.motor_pwm[i];
      pwm.sat_motor[i] = s.motor_pwm[i];
      pwm.current_motor_ma[i] = saturate<uint16_t>(s.motor_current_a[i] * 1000.0);
    }
    pwm.vz_ref = static_cast<float>(-truth.target_velocity_mps.z() * 1000.0);
    p.pwm = pwm;
  }
  if (selected(options, ardrone_protocol::kTagAltitude))
  {
    ardrone_protocol::NavdataAltitude a;
    a.altitude_vision_mm = altitude_mm;
    a.altitude_vz_mm_s = static_cast<float>(s.altitude_vz_mps * 1000.0);  // up positive, as the driver reads it
    a.altitude_ref_mm = altitude_mm;
    a.altitude_raw_mm = sonar_mm;
    a.obs_acc_z = static_cast<float>(-s.linear_acceleration_mps2.z());
    a.obs_alt = static_cast<float>(s.altitude_m);
    a.obs_x = {static_cast<float>(s.altitude_m), static_cast<float>(s.altitude_vz_mps), 0.0f};
    a.obs_state = truth.airborne() ? 1u : 0u;
    a.est_vb = {static_cast<float>(v_drone_mm_s.x() * 1e-3), static_cast<float>(v_drone_mm_s.y() * 1e-3)};
    a.est_state = a.obs_state;
    p.altitude = a;
  }
  if (selected(options, ardrone_protocol::kTagVision))
  {
    ardrone_protocol::NavdataVision v;
    v.vision_state = 2;
    v.new_raw_picture = saturate<int32_t>(c.video_frame_number);
    v.theta_capture_rad = static_cast<float>(-s.pitch_rad);
    v.phi_capture_rad = static_cast<float>(s.roll_rad);
    v.psi_capture_rad = static_cast<float>(-s.yaw_rad);
    v.altitude_capture = altitude_mm;
    v.time_capture_ms = saturate<uint32_t>(s.drone_time_s * 1000.0);
    v.body_v_mm_s = toFloats(v_drone_mm_s, 1.0);
    p.vision = v;
  }
  if (selected(options, ardrone_protocol::kTagVisionDetect))
  {
    p.vision_detect = ardrone_protocol::NavdataVisionDetect{};
  }
  if (selected(options, ardrone_protocol::kTagWatchdog))
  {
    p.watchdog = ardrone_protocol::NavdataWatchdog{c.watchdog_ms};
  }
  if (s.has_pressure && selected(options, ardrone_protocol::kTagPressureRaw))
  {
    ardrone_protocol::NavdataPressureRaw pr;
    pr.up = saturate<int32_t>(s.pressure_pa);
    pr.ut = saturate<int16_t>(s.temperature_c * 10.0);
    pr.temperature_0p1_c = saturate<int32_t>(s.temperature_c * 10.0);
    pr.pressure_pa = saturate<int32_t>(s.pressure_pa);
    p.pressure_raw = pr;
  }
  if (s.has_magnetometer && selected(options, ardrone_protocol::kTagMagneto))
  {
    ardrone_protocol::NavdataMagneto m;
    const Eigen::Vector3d b_mg = toDroneAxes(s.magnetic_field_t) * kTeslaToMilliGauss;
    for (int i = 0; i < 3; ++i)
    {
      m.m_raw[i] = saturate<int16_t>(b_mg[i]);
    }
    m.magneto_raw_mg = toFloats(b_mg, 1.0);
    m.magneto_rectified_mg = m.magneto_raw_mg;
    m.heading_unwrapped_deg = static_cast<float>(c.heading_fusion_unwrapped_deg);
    m.heading_gyro_unwrapped_deg = static_cast<float>(c.heading_fusion_unwrapped_deg);
    m.heading_fusion_unwrapped_deg = static_cast<float>(c.heading_fusion_unwrapped_deg);
    m.magneto_calibration_ok = 1;
    m.magneto_radius_mg = static_cast<float>(b_mg.norm());
    p.magneto = m;
  }
  if (selected(options, ardrone_protocol::kTagWindSpeed))
  {
    p.wind_speed = ardrone_protocol::NavdataWindSpeed{};  // the simulated room has no wind
  }
  if (selected(options, ardrone_protocol::kTagKalmanPressure))
  {
    ardrone_protocol::NavdataKalmanPressure k;
    k.est_z = static_cast<float>(s.altitude_m);
    k.est_zdot = static_cast<float>(s.altitude_vz_mps);
    k.bool_effet_sol = truth.airborne() && s.altitude_m < 0.3 ? 1 : 0;
    k.flag_rejet_us = s.sonar_valid ? 0 : 1;
    p.kalman_pressure = k;
  }
  if (selected(options, ardrone_protocol::kTagHdVideoStream))
  {
    ardrone_protocol::NavdataHdVideoStream h;
    h.frame_number = c.video_frame_number;
    p.hdvideo_stream = h;
  }
  if (selected(options, ardrone_protocol::kTagWifi))
  {
    p.wifi = ardrone_protocol::NavdataWifi{1};
  }
  return p;
}

}  // namespace ardrone_emulator
