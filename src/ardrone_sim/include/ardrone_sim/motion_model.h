#ifndef ARDRONE_SIM_MOTION_MODEL_H
#define ARDRONE_SIM_MOTION_MODEL_H

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ardrone_protocol/config_keys.h"
#include "ardrone_sim/command.h"

namespace ardrone_sim
{
constexpr double kGravityMps2 = 9.80665;

// Flight states of the simulated firmware. ctrlStateMajor() gives the navdata ctrl_state value.
enum class FlightState
{
  kLanded,
  kTakingOff,
  kHovering,
  kFlying,
  kLanding,
  kEmergency
};

const char* toString(FlightState state);
// Major ctrl_state of docs/PROTOCOL.md §4.4: landed 2, flying 3, hovering 4, take-off 6,
// landing 8; emergency reports 0 (DEFAULT) with the emergency state bit set.
uint16_t ctrlStateMajor(FlightState state);
// Motors running (take-off, hover, flight, landing).
bool motorsOn(FlightState state);

// Parameters of the paper's motion model (section 3.1.1). Defaults are the paper's values; the
// mass is 1 kg because the paper's inertia (0.0241, 0.0232, 0.0451) kg m^2 is that of a
// homogeneous 1 kg box of the stated dimensions.
struct MotionParams
{
  double mass_kg = 1.0;
  Eigen::Vector3d dimensions_m{0.525, 0.515, 0.115};
  Eigen::Vector3d inertia_kgm2{0.0241, 0.0232, 0.0451};
  // Linear drag D_b (N s/m): the drag force is D_b * v; velocity time constant m / D_b.
  double drag_coefficient_nspm = 2.0;
  // D_r = rotational_drag_factor * D_b (the paper: 20), yaw time constant I_zz / D_r.
  double rotational_drag_factor = 20.0;
  // Angle of attack per unit horizontal velocity, P_theta (rad per m/s).
  double p_theta_rad_per_mps = 0.057;
  // Eq. 18: v = velocity_gain * s * theta_max, theta_max in degrees (m/s per degree).
  double velocity_gain_mps_per_deg = 0.2967;
  // ardrone_autonomy's control:euler_angle_max (rad). The simulator flies with the largest value
  // the drone accepts, 0.52 rad (the Developer Guide's "0.52 (ie. 30 deg)"), the paper's 30 deg.
  double euler_angle_max_rad = ardrone_protocol::kEulerAngleMaxLimitRad;
  double control_vz_max_mps = 0.7;
  double control_yaw_radps = 1.7453292519943295;
  // Altitude limits above the surface below the drone (control:altitude_max / altitude_min).
  double altitude_max_m = 3.0;
  double altitude_min_m = 0.05;
  double takeoff_altitude_m = 0.8;
  double takeoff_climb_rate_mps = 0.5;
  double landing_descent_rate_mps = 0.4;
  double vertical_accel_max_mps2 = 4.0;
  // Battery: seconds of flight on a full battery (AR.Drone 2 HD battery, 1500 mAh: ~18 min),
  // start charge, the low-battery threshold (state bit 15; take-off refused at or below it).
  double battery_flight_time_s = 1080.0;
  double battery_initial_percent = 100.0;
  double battery_low_percent = 20.0;
  double battery_full_voltage_v = 12.6;
  double battery_empty_voltage_v = 9.0;

  void validate() const;
  // base_link (the body centre) sits this high above the surface when landed.
  double landedHeight() const
  {
    return 0.5 * dimensions_m.z();
  }
  double velocityTimeConstant() const
  {
    return mass_kg / drag_coefficient_nspm;
  }
  double yawTimeConstant() const
  {
    return inertia_kgm2.z() / (rotational_drag_factor * drag_coefficient_nspm);
  }
  // Eq. 18: steady horizontal speed (m/s) for the control signal s (fraction of euler_angle_max).
  double steadyVelocity(double s) const;
};

// The true state of the drone, REP-103: world = map (x, y on the floor, z up), body = base_link.
struct DroneState
{
  double time_s = 0.0;
  FlightState flight_state = FlightState::kLanded;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();         // base_link origin in the world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();       // world frame
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();  // world frame, over the last step
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  // body frame
  double ground_height_m = 0.0;  // height of the surface below the drone (floor 0 or a box top)
  bool hover_mode = true;        // the last command was auto-hover
  // Commanded velocity in the heading frame (x forward, y left, z up) and yaw rate.
  Eigen::Vector3d target_velocity_mps = Eigen::Vector3d::Zero();
  double target_yaw_rate_radps = 0.0;
  double battery_percent = 100.0;
  double battery_voltage_v = 12.6;
  bool battery_low = false;

  bool airborne() const;
  // R_world_base = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Matrix3d rotation() const;
  Eigen::Isometry3d pose() const;
  Eigen::Vector3d bodyVelocity() const;
  // Horizontal velocity in the heading frame (yaw only): x forward, y left, z up.
  Eigen::Vector3d headingVelocity() const;
};

// The paper's motion model (3.1.1) of the stabilised AR.Drone. Without commands the drone hovers
// in place. A tilt command s asks for the eq. 18 velocity v = 0.2967 s theta_max; the model
// applies the force D_b v_target against the linear drag D_b v, so the velocity approaches the
// target with time constant m / D_b. The net horizontal acceleration is limited to what the
// drone's tilt can give, g tan(max(commanded tilt, P_theta |v|)): from rest the velocity ramps
// at g tan(s theta_max), the real drone's slope (Figure 9), and reaches its plateau in about
// 2 s; without a command, drag alone stops it (slightly slower than the real drone, as in the
// paper). Roll and pitch follow the horizontal velocity through the angle of attack,
// pitch = P_theta v_forward, roll = -P_theta v_left. Yaw uses D_r = 20 D_b and I_zz; vertical
// motion balances thrust against gravity and drag. Take-off, landing, emergency and battery
// drain follow the firmware's behaviour.
class MotionModel
{
public:
  // The drone starts landed at (x, y) on a surface of height surface_z_m, heading yaw_rad.
  MotionModel(const MotionParams& params, double x_m, double y_m, double surface_z_m, double yaw_rad);

  // ardrone_autonomy /ardrone/takeoff: accepted when landed, not in emergency and the battery is
  // above the low threshold. Returns whether it was accepted.
  bool takeoff();
  // /ardrone/land: accepted while taking off, hovering or flying.
  bool land();
  // /ardrone/reset (emergency toggle): any state -> emergency (motors cut, the drone falls);
  // emergency -> landed, once the drone is on the ground. Returns false if refused.
  bool toggleEmergency();

  // Advance by dt_s with the command, a disturbance velocity added to the true motion while
  // airborne (world frame, m/s; the noise model's hover wander, zero for the paper's perfect
  // hover), and the height of the surface under the drone.
  void step(double dt_s, const PilotCommand& command, const Eigen::Vector3d& disturbance_mps, double ground_height_m);

  const DroneState& state() const
  {
    return state_;
  }
  const MotionParams& params() const
  {
    return params_;
  }
  // Replaces the parameters from the next step on (e.g. an AT*CONFIG of euler_angle_max); the
  // state is kept. Throws std::invalid_argument (and keeps the old ones) if they are bad.
  void setParams(const MotionParams& params);

private:
  void updateAttitude(double dt_s);

  MotionParams params_;
  DroneState state_;
  Eigen::Vector3d model_velocity_mps_ = Eigen::Vector3d::Zero();  // the deterministic model's velocity
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_MOTION_MODEL_H
