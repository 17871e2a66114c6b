#ifndef ARDRONE_EMULATOR_NAVDATA_COMPOSER_H
#define ARDRONE_EMULATOR_NAVDATA_COMPOSER_H

#include <cstdint>

#include <Eigen/Core>

#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_sim/motion_model.h"
#include "ardrone_sim/sensor_model.h"

namespace ardrone_emulator
{
// Option tags the emulator fills (bit n = tag n): every block ardrone_protocol decodes.
constexpr uint32_t kEmulatedNavdataOptions =
    (1u << ardrone_protocol::kTagDemo) | (1u << ardrone_protocol::kTagTime) |
    (1u << ardrone_protocol::kTagRawMeasures) | (1u << ardrone_protocol::kTagPhysMeasures) |
    (1u << ardrone_protocol::kTagEulerAngles) | (1u << ardrone_protocol::kTagReferences) |
    (1u << ardrone_protocol::kTagTrims) | (1u << ardrone_protocol::kTagPwm) | (1u << ardrone_protocol::kTagAltitude) |
    (1u << ardrone_protocol::kTagVision) | (1u << ardrone_protocol::kTagVisionDetect) |
    (1u << ardrone_protocol::kTagWatchdog) | (1u << ardrone_protocol::kTagPressureRaw) |
    (1u << ardrone_protocol::kTagMagneto) | (1u << ardrone_protocol::kTagWindSpeed) |
    (1u << ardrone_protocol::kTagKalmanPressure) | (1u << ardrone_protocol::kTagHdVideoStream) |
    (1u << ardrone_protocol::kTagWifi);

// The blocks an AR.Drone 1.0 firmware sends: the 2.0 added the pressure sensor and the magnetometer
// (pressure_raw, magneto, and the wind_speed and kalman_pressure estimates built on them) and the
// USB recording stream (hdvideo_stream); a 1.0 has none of them (docs/PROTOCOL.md §4).
constexpr uint32_t kArdrone1NavdataOptions =
    kEmulatedNavdataOptions & ~((1u << ardrone_protocol::kTagPressureRaw) | (1u << ardrone_protocol::kTagMagneto) |
                                (1u << ardrone_protocol::kTagWindSpeed) | (1u << ardrone_protocol::kTagKalmanPressure) |
                                (1u << ardrone_protocol::kTagHdVideoStream));

// What the firmware knows besides the simulator's sample: header fields, the command it is
// executing and a few counters.
struct NavdataContext
{
  uint32_t state = 0;     // the complete state word (docs/PROTOCOL.md §4.2)
  uint32_t sequence = 0;  // packet sequence number
  uint16_t ctrl_state_minor = 0;
  ardrone_protocol::PcmdArgs pcmd;  // the progressive command being flown (flag 0 = hover)
  uint32_t pcmd_sequence = 0;       // its AT sequence number
  double pcmd_time_s = 0.0;         // drone clock when it arrived, s
  uint32_t video_frame_number = 0;
  double heading_fusion_unwrapped_deg = 0.0;  // drone convention (clockwise), not wrapped
  int32_t watchdog_ms = 0;                    // time since the last AT command, ms (saturated)
};

// REP-103 vector (x forward, y left, z up) -> the drone's body axes (x forward, y right, z down).
inline Eigen::Vector3d toDroneAxes(const Eigen::Vector3d& v)
{
  return Eigen::Vector3d(v.x(), -v.y(), -v.z());
}

// One navdata packet in the drone's own conventions, the inverse of ardrone_driver's conversions
// (docs/PROTOCOL.md §4.5, 6): angles in milli-degrees with theta positive nose up, psi
// clockwise; velocities in mm/s and accelerations in mg on the drone's axes (x forward, y right,
// z down); gyros in deg/s; altitude in mm; magnetometer in mG; pressure in Pa, temperature in
// 0.1 deg C. `options` selects the blocks (bit n = tag n, masked by kEmulatedNavdataOptions).
ardrone_protocol::NavdataPacket composeNavdata(const ardrone_sim::SensorSample& sample,
                                               const ardrone_sim::DroneState& truth,
                                               const ardrone_sim::MotionParams& motion, const NavdataContext& context,
                                               uint32_t options);

// A bootstrap packet: header, state word, sequence and the checksum block only (24 bytes).
ardrone_protocol::NavdataPacket bootstrapNavdata(uint32_t state, uint32_t sequence);

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_NAVDATA_COMPOSER_H
