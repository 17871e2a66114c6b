#ifndef ARDRONE_PROTOCOL_CONFIG_KEYS_H
#define ARDRONE_PROTOCOL_CONFIG_KEYS_H

#include <cstdint>
#include <string>

namespace ardrone_protocol
{
// The drone's ports (docs/PROTOCOL.md §1.1): navdata UDP drone -> client, video TCP on
// 2.0 / UDP on 1.0, AT commands UDP client -> drone, control TCP (configuration dump).
constexpr uint16_t kNavdataPort = 5554;
constexpr uint16_t kVideoPort = 5555;
constexpr uint16_t kAtPort = 5556;
constexpr uint16_t kControlPort = 5559;

// The navdata trigger datagram: int32 1 = unicast (docs/PROTOCOL.md §1.2).
constexpr uint8_t kNavdataTrigger[4] = {0x01, 0x00, 0x00, 0x00};
// AR.Drone 1.0 UDP video wake-up byte (docs/PROTOCOL.md §5.1).
constexpr uint8_t kVideoWakeup = 0x01;

// Accepted ranges of the control keys (docs/PROTOCOL.md §3.2). The Developer
// Guide gives euler_angle_max as "between 0 and 0.52 (ie. 30 deg)": 0.52 rad is the largest value
// the drone accepts, used by the driver, the emulator and the simulator alike.
constexpr double kEulerAngleMaxLimitRad = 0.52;  // control:euler_angle_max in (0, 0.52] rad
constexpr double kControlVzMaxMinMmS = 200.0;    // control:control_vz_max in [200, 2000] mm/s
constexpr double kControlVzMaxMaxMmS = 2000.0;
constexpr double kControlYawMinRadS = 0.7;  // control:control_yaw in [0.7, 6.11] rad/s
constexpr double kControlYawMaxRadS = 6.11;
constexpr int kAltitudeMaxMinMm = 500;     // control:altitude_max in [500, 100000] mm
constexpr int kAltitudeMaxMaxMm = 100000;  // 100000 = no limit
constexpr int kAltitudeMinMinMm = 50;      // control:altitude_min in [50, 10000] mm
constexpr int kAltitudeMinMaxMm = 10000;

// True when a value lies in the accepted range of its key.
constexpr bool eulerAngleMaxAccepted(double rad)
{
  return rad > 0.0 && rad <= kEulerAngleMaxLimitRad;
}
constexpr bool controlVzMaxAccepted(double mm_s)
{
  return mm_s >= kControlVzMaxMinMmS && mm_s <= kControlVzMaxMaxMmS;
}
constexpr bool controlYawAccepted(double rad_s)
{
  return rad_s >= kControlYawMinRadS && rad_s <= kControlYawMaxRadS;
}
constexpr bool altitudeMaxAccepted(double mm)
{
  return mm >= kAltitudeMaxMinMm && mm <= kAltitudeMaxMaxMm;
}
constexpr bool altitudeMinAccepted(double mm)
{
  return mm >= kAltitudeMinMinMm && mm <= kAltitudeMinMaxMm;
}

// The SDK's outdoor defaults of the same keys: 20 deg, 1000 mm/s, 200 deg/s.
constexpr double kOutdoorEulerAngleMaxRad = 0.3490658503988659;
constexpr double kOutdoorControlVzMaxMmS = 1000.0;
constexpr double kOutdoorControlYawRadS = 3.490658503988659;

// video:video_codec values (docs/PROTOCOL.md §5.2).
constexpr int kCodecUvlc = 0x20;       // AR.Drone 1.0
constexpr int kCodecP264 = 0x40;       // AR.Drone 1.0
constexpr int kCodecFirst20 = 0x80;    // first AR.Drone 2.0 codec (MP4_360P)
constexpr int kCodecH264_360p = 0x81;  // AR.Drone 2.0 live 640x360 H.264
constexpr int kCodecLast20 = 0x88;     // last AR.Drone 2.0 codec (MP4_360P_H264_360P)

// video:video_channel: 0 front, 1 bottom; AR.Drone 1.0 adds the two picture-in-picture modes.
constexpr int kVideoChannelFront = 0;
constexpr int kVideoChannelBottom = 1;
// Number of video channels of an AR.Drone model (1 or 2): 4 on a 1.0, 2 on a 2.0.
constexpr int videoChannelCount(int model)
{
  return model == 1 ? 4 : 2;
}
// What video:video_channel `channel` shows: "front", "bottom", "front with bottom inset",
// "bottom with front inset" (0..3; 2 and 3 on an AR.Drone 1.0 only), "unknown" for anything else.
const char* videoChannelName(int channel);

// Parses the text of the drone's configuration dump (AT*CTRL=4 over TCP 5559): lines
// "section:key = value"; the dump ends with a NUL byte. Returns the value of `key`, or "" if absent.
std::string findConfigValue(const std::string& dump, const std::string& key);

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_CONFIG_KEYS_H
