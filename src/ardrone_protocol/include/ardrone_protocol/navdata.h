#ifndef ARDRONE_PROTOCOL_NAVDATA_H
#define ARDRONE_PROTOCOL_NAVDATA_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace ardrone_protocol
{
// Navdata packet framing (docs/PROTOCOL.md §4.1). All values little-endian, packed.
constexpr uint32_t kNavdataMagic = 0x55667788u;
// Accepted as node-ar-drone does; its origin is unverified (docs/PROTOCOL.md §4.1).
constexpr uint32_t kNavdataMagicAlt = 0x55667789u;
constexpr size_t kNavdataHeaderBytes = 16;
constexpr size_t kNavdataChecksumBlockBytes = 8;
constexpr size_t kNavdataMinBytes = kNavdataHeaderBytes + kNavdataChecksumBlockBytes;
constexpr size_t kNavdataMaxBytes = 4096;
constexpr uint16_t kNavdataChecksumTag = 0xFFFF;
// Tags >= this are firmware-specific (zimmu_3000 in SDK 2.0.1; gps, camera_settings, host on 2.4.x).
constexpr uint16_t kNavdataFirstFirmwareSpecificTag = 27;
constexpr uint16_t kNavdataLastFirmwareSpecificTag = 31;

// Drone state word bits (docs/PROTOCOL.md §4.2).
enum StateBit : uint32_t
{
  kStateFlying = 1u << 0,
  kStateVideo = 1u << 1,
  kStateVision = 1u << 2,
  kStateControl = 1u << 3,
  kStateAltitude = 1u << 4,
  kStateUserFeedbackStart = 1u << 5,
  kStateCommandAck = 1u << 6,
  kStateCamera = 1u << 7,
  kStateTravelling = 1u << 8,
  kStateUsb = 1u << 9,
  kStateNavdataDemo = 1u << 10,
  kStateNavdataBootstrap = 1u << 11,
  kStateMotors = 1u << 12,
  kStateComLost = 1u << 13,
  kStateSoftwareFault = 1u << 14,
  kStateVbatLow = 1u << 15,
  kStateUserEmergency = 1u << 16,
  kStateTimerElapsed = 1u << 17,
  kStateMagnetoNeedsCalib = 1u << 18,
  kStateAnglesOutOfRange = 1u << 19,
  kStateWind = 1u << 20,
  kStateUltrasound = 1u << 21,
  kStateCutout = 1u << 22,
  kStatePicVersion = 1u << 23,
  kStateAtcodecThread = 1u << 24,
  kStateNavdataThread = 1u << 25,
  kStateVideoThread = 1u << 26,
  kStateAcqThread = 1u << 27,
  kStateCtrlWatchdog = 1u << 28,
  kStateAdcWatchdog = 1u << 29,
  kStateComWatchdog = 1u << 30,
  kStateEmergency = 1u << 31,
};
// Name of state bit 0..31 (snake_case, for diagnostics).
const char* stateBitName(int bit);

// Option tags (docs/PROTOCOL.md §4.3).
enum NavdataTag : uint16_t
{
  kTagDemo = 0,
  kTagTime = 1,
  kTagRawMeasures = 2,
  kTagPhysMeasures = 3,
  kTagGyrosOffsets = 4,
  kTagEulerAngles = 5,
  kTagReferences = 6,
  kTagTrims = 7,
  kTagRcReferences = 8,
  kTagPwm = 9,
  kTagAltitude = 10,
  kTagVisionRaw = 11,
  kTagVisionOf = 12,
  kTagVision = 13,
  kTagVisionPerf = 14,
  kTagTrackersSend = 15,
  kTagVisionDetect = 16,
  kTagWatchdog = 17,
  kTagAdcDataFrame = 18,
  kTagVideoStream = 19,
  kTagGames = 20,
  kTagPressureRaw = 21,
  kTagMagneto = 22,
  kTagWindSpeed = 23,
  kTagKalmanPressure = 24,
  kTagHdVideoStream = 25,
  kTagWifi = 26,
};

// ctrl_state major states (docs/PROTOCOL.md §4.4): ctrl_state >> 16.
enum CtrlState : uint16_t
{
  kCtrlDefault = 0,
  kCtrlInit = 1,
  kCtrlLanded = 2,
  kCtrlFlying = 3,
  kCtrlHovering = 4,
  kCtrlTest = 5,
  kCtrlTransTakeoff = 6,
  kCtrlTransGotofix = 7,
  kCtrlTransLanding = 8,
  kCtrlTransLooping = 9,
};

// Drone clock of option 1: upper 11 bits whole seconds, lower 21 bits microseconds (section 4.6).
double droneTimeSeconds(uint32_t raw);
// Inverse of droneTimeSeconds for t in [0, 2048) s (wraps), for encoders.
uint32_t droneTimeRaw(double seconds);

// Each block mirrors the SDK 2.0.1 struct field by field (units of the wire in the names; drone
// axes: x forward, y right, z down). visit() lists the fields in wire order; the one list serves
// the decoder, the encoder and the size check. kWireSize includes the 4-byte tag/size header.

struct NavdataDemo
{
  static constexpr uint16_t kTag = kTagDemo;
  static constexpr size_t kWireSize = 148;
  uint32_t ctrl_state = 0;
  uint32_t battery_percent = 0;
  float theta_mdeg = 0.0f;  // pitch, positive nose up
  float phi_mdeg = 0.0f;    // roll, positive right wing down
  float psi_mdeg = 0.0f;    // yaw, positive clockwise seen from above
  int32_t altitude_mm = 0;
  float vx_mm_s = 0.0f;
  float vy_mm_s = 0.0f;
  float vz_mm_s = 0.0f;
  uint32_t num_frames = 0;
  std::array<float, 9> detection_camera_rot{};
  std::array<float, 3> detection_camera_trans{};
  uint32_t detection_tag_index = 0;
  uint32_t detection_camera_type = 0;
  std::array<float, 9> drone_camera_rot{};
  std::array<float, 3> drone_camera_trans{};
  template <class F>
  void visit(F& f)
  {
    f(ctrl_state), f(battery_percent), f(theta_mdeg), f(phi_mdeg), f(psi_mdeg), f(altitude_mm), f(vx_mm_s);
    f(vy_mm_s), f(vz_mm_s), f(num_frames), f(detection_camera_rot), f(detection_camera_trans);
    f(detection_tag_index), f(detection_camera_type), f(drone_camera_rot), f(drone_camera_trans);
  }
};

struct NavdataTime
{
  static constexpr uint16_t kTag = kTagTime;
  static constexpr size_t kWireSize = 8;
  uint32_t time_raw = 0;  // see droneTimeSeconds()
  template <class F>
  void visit(F& f)
  {
    f(time_raw);
  }
};

struct NavdataRawMeasures
{
  static constexpr uint16_t kTag = kTagRawMeasures;
  static constexpr size_t kWireSize = 52;
  std::array<uint16_t, 3> raw_accs{};      // LSB
  std::array<int16_t, 3> raw_gyros{};      // LSB
  std::array<int16_t, 2> raw_gyros_110{};  // LSB, x/y gyros in the 110 deg/s range
  uint32_t vbat_raw_mv = 0;
  uint16_t us_debut_echo = 0;
  uint16_t us_fin_echo = 0;
  uint16_t us_association_echo = 0;
  uint16_t us_distance_echo = 0;
  uint16_t us_courbe_temps = 0;
  uint16_t us_courbe_valeur = 0;
  uint16_t us_courbe_ref = 0;
  uint16_t flag_echo_ini = 0;
  uint16_t nb_echo = 0;
  uint32_t sum_echo = 0;
  int32_t alt_temp_raw_mm = 0;  // raw sonar altitude
  int16_t gradient = 0;
  template <class F>
  void visit(F& f)
  {
    f(raw_accs), f(raw_gyros), f(raw_gyros_110), f(vbat_raw_mv), f(us_debut_echo), f(us_fin_echo);
    f(us_association_echo), f(us_distance_echo), f(us_courbe_temps), f(us_courbe_valeur), f(us_courbe_ref);
    f(flag_echo_ini), f(nb_echo), f(sum_echo), f(alt_temp_raw_mm), f(gradient);
  }
};

struct NavdataPhysMeasures
{
  static constexpr uint16_t kTag = kTagPhysMeasures;
  static constexpr size_t kWireSize = 46;
  float accs_temp_k = 0.0f;
  uint16_t gyro_temp = 0;                   // LSB
  std::array<float, 3> phys_accs_mg{};      // milli-g, drone axes
  std::array<float, 3> phys_gyros_deg_s{};  // deg/s, drone axes
  uint32_t alim3v3 = 0;
  uint32_t vref_epson = 0;
  uint32_t vref_idg = 0;
  template <class F>
  void visit(F& f)
  {
    f(accs_temp_k), f(gyro_temp), f(phys_accs_mg), f(phys_gyros_deg_s), f(alim3v3), f(vref_epson), f(vref_idg);
  }
};

struct NavdataEulerAngles
{
  static constexpr uint16_t kTag = kTagEulerAngles;
  static constexpr size_t kWireSize = 12;
  float theta_a_mdeg = 0.0f;  // accelerometer-derived pitch
  float phi_a_mdeg = 0.0f;    // accelerometer-derived roll
  template <class F>
  void visit(F& f)
  {
    f(theta_a_mdeg), f(phi_a_mdeg);
  }
};

struct NavdataReferences
{
  static constexpr uint16_t kTag = kTagReferences;
  static constexpr size_t kWireSize = 88;
  int32_t ref_theta_mdeg = 0;
  int32_t ref_phi_mdeg = 0;
  int32_t ref_theta_i_mdeg = 0;
  int32_t ref_phi_i_mdeg = 0;
  int32_t ref_pitch = 0;
  int32_t ref_roll = 0;
  int32_t ref_yaw_mdeg_s = 0;
  int32_t ref_psi_mdeg = 0;
  float vx_ref = 0.0f;
  float vy_ref = 0.0f;
  float theta_mod = 0.0f;
  float phi_mod = 0.0f;
  float k_v_x = 0.0f;
  float k_v_y = 0.0f;
  uint32_t k_mode = 0;
  float ui_time = 0.0f;
  float ui_theta = 0.0f;
  float ui_phi = 0.0f;
  float ui_psi = 0.0f;
  float ui_psi_accuracy = 0.0f;
  int32_t ui_seq = 0;
  template <class F>
  void visit(F& f)
  {
    f(ref_theta_mdeg), f(ref_phi_mdeg), f(ref_theta_i_mdeg), f(ref_phi_i_mdeg), f(ref_pitch), f(ref_roll);
    f(ref_yaw_mdeg_s), f(ref_psi_mdeg), f(vx_ref), f(vy_ref), f(theta_mod), f(phi_mod), f(k_v_x), f(k_v_y);
    f(k_mode), f(ui_time), f(ui_theta), f(ui_phi), f(ui_psi), f(ui_psi_accuracy), f(ui_seq);
  }
};

struct NavdataTrims
{
  static constexpr uint16_t kTag = kTagTrims;
  static constexpr size_t kWireSize = 16;
  float angular_rates_trim_r = 0.0f;
  float euler_angles_trim_theta_mdeg = 0.0f;
  float euler_angles_trim_phi_mdeg = 0.0f;
  template <class F>
  void visit(F& f)
  {
    f(angular_rates_trim_r), f(euler_angles_trim_theta_mdeg), f(euler_angles_trim_phi_mdeg);
  }
};

struct NavdataPwm
{
  static constexpr uint16_t kTag = kTagPwm;
  static constexpr size_t kWireSize = 76;
  std::array<uint8_t, 4> motor{};  // PWM 0..255
  std::array<uint8_t, 4> sat_motor{};
  float gaz_feed_forward = 0.0f;
  float gaz_altitude = 0.0f;
  float altitude_integral = 0.0f;
  float vz_ref = 0.0f;
  int32_t u_pitch = 0;
  int32_t u_roll = 0;
  int32_t u_yaw = 0;
  float yaw_u_i = 0.0f;
  int32_t u_pitch_planif = 0;
  int32_t u_roll_planif = 0;
  int32_t u_yaw_planif = 0;
  float u_gaz_planif = 0.0f;
  std::array<uint16_t, 4> current_motor_ma{};
  float altitude_prop = 0.0f;
  float altitude_der = 0.0f;
  template <class F>
  void visit(F& f)
  {
    f(motor), f(sat_motor), f(gaz_feed_forward), f(gaz_altitude), f(altitude_integral), f(vz_ref), f(u_pitch);
    f(u_roll), f(u_yaw), f(yaw_u_i), f(u_pitch_planif), f(u_roll_planif), f(u_yaw_planif), f(u_gaz_planif);
    f(current_motor_ma), f(altitude_prop), f(altitude_der);
  }
};

struct NavdataAltitude
{
  static constexpr uint16_t kTag = kTagAltitude;
  static constexpr size_t kWireSize = 56;
  int32_t altitude_vision_mm = 0;
  float altitude_vz_mm_s = 0.0f;
  int32_t altitude_ref_mm = 0;
  int32_t altitude_raw_mm = 0;  // sonar
  float obs_acc_z = 0.0f;
  float obs_alt = 0.0f;
  std::array<float, 3> obs_x{};
  uint32_t obs_state = 0;
  std::array<float, 2> est_vb{};
  uint32_t est_state = 0;
  template <class F>
  void visit(F& f)
  {
    f(altitude_vision_mm), f(altitude_vz_mm_s), f(altitude_ref_mm), f(altitude_raw_mm), f(obs_acc_z), f(obs_alt);
    f(obs_x), f(obs_state), f(est_vb), f(est_state);
  }
};

struct NavdataVision
{
  static constexpr uint16_t kTag = kTagVision;
  static constexpr size_t kWireSize = 92;
  uint32_t vision_state = 0;
  int32_t vision_misc = 0;
  float vision_phi_trim = 0.0f;
  float vision_phi_ref_prop = 0.0f;
  float vision_theta_trim = 0.0f;
  float vision_theta_ref_prop = 0.0f;
  int32_t new_raw_picture = 0;
  float theta_capture_rad = 0.0f;  // attitude at picture capture (rad: equals demo theta in the capture)
  float phi_capture_rad = 0.0f;
  float psi_capture_rad = 0.0f;
  int32_t altitude_capture = 0;
  // Drone clock in ms: the real capture holds 362969 next to an option-1 time of 362.979 s, so
  // this field is not in the 11/21-bit format of option 1 that docs/PROTOCOL.md §4.5 suggests.
  uint32_t time_capture_ms = 0;
  std::array<float, 3> body_v_mm_s{};
  float delta_phi = 0.0f;
  float delta_theta = 0.0f;
  float delta_psi = 0.0f;
  uint32_t gold_defined = 0;
  uint32_t gold_reset = 0;
  float gold_x = 0.0f;
  float gold_y = 0.0f;
  template <class F>
  void visit(F& f)
  {
    f(vision_state), f(vision_misc), f(vision_phi_trim), f(vision_phi_ref_prop), f(vision_theta_trim);
    f(vision_theta_ref_prop), f(new_raw_picture), f(theta_capture_rad), f(phi_capture_rad), f(psi_capture_rad);
    f(altitude_capture), f(time_capture_ms), f(body_v_mm_s), f(delta_phi), f(delta_theta), f(delta_psi);
    f(gold_defined), f(gold_reset), f(gold_x), f(gold_y);
  }
};

struct NavdataVisionDetect
{
  static constexpr uint16_t kTag = kTagVisionDetect;
  static constexpr size_t kWireSize = 328;
  static constexpr size_t kMaxDetections = 4;
  uint32_t nb_detected = 0;
  std::array<uint32_t, 4> type{};    // (camera source << 16) | tag type
  std::array<uint32_t, 4> xc{};      // 0..1000 of the image width
  std::array<uint32_t, 4> yc{};      // 0..1000 of the image height
  std::array<uint32_t, 4> width{};   // 0..1000
  std::array<uint32_t, 4> height{};  // 0..1000
  std::array<uint32_t, 4> dist_cm{};
  std::array<float, 4> orientation_angle_deg{};
  std::array<float, 36> rotation{};     // 4 x matrix33
  std::array<float, 12> translation{};  // 4 x vector31
  std::array<uint32_t, 4> camera_source{};
  template <class F>
  void visit(F& f)
  {
    f(nb_detected), f(type), f(xc), f(yc), f(width), f(height), f(dist_cm), f(orientation_angle_deg), f(rotation);
    f(translation), f(camera_source);
  }
};

struct NavdataWatchdog
{
  static constexpr uint16_t kTag = kTagWatchdog;
  static constexpr size_t kWireSize = 8;
  int32_t watchdog = 0;
  template <class F>
  void visit(F& f)
  {
    f(watchdog);
  }
};

struct NavdataPressureRaw
{
  static constexpr uint16_t kTag = kTagPressureRaw;
  static constexpr size_t kWireSize = 18;
  int32_t up = 0;                 // raw pressure, LSB
  int16_t ut = 0;                 // raw temperature, LSB
  int32_t temperature_0p1_c = 0;  // 0.1 deg C
  int32_t pressure_pa = 0;
  template <class F>
  void visit(F& f)
  {
    f(up), f(ut), f(temperature_0p1_c), f(pressure_pa);
  }
};

struct NavdataMagneto
{
  static constexpr uint16_t kTag = kTagMagneto;
  static constexpr size_t kWireSize = 75;
  std::array<int16_t, 3> m_raw{};         // mx, my, mz, LSB
  std::array<float, 3> magneto_raw_mg{};  // body frame, milli-gauss
  std::array<float, 3> magneto_rectified_mg{};
  std::array<float, 3> magneto_offset_mg{};
  float heading_unwrapped_deg = 0.0f;
  float heading_gyro_unwrapped_deg = 0.0f;
  float heading_fusion_unwrapped_deg = 0.0f;  // equals demo psi/1000 in the real capture: degrees
  uint8_t magneto_calibration_ok = 0;
  uint32_t magneto_state = 0;
  float magneto_radius_mg = 0.0f;
  float error_mean_mg = 0.0f;
  float error_var_mg2 = 0.0f;
  template <class F>
  void visit(F& f)
  {
    f(m_raw), f(magneto_raw_mg), f(magneto_rectified_mg), f(magneto_offset_mg), f(heading_unwrapped_deg);
    f(heading_gyro_unwrapped_deg), f(heading_fusion_unwrapped_deg), f(magneto_calibration_ok), f(magneto_state);
    f(magneto_radius_mg), f(error_mean_mg), f(error_var_mg2);
  }
};

struct NavdataWindSpeed
{
  static constexpr uint16_t kTag = kTagWindSpeed;
  static constexpr size_t kWireSize = 56;
  float wind_speed_m_s = 0.0f;
  float wind_angle_rad = 0.0f;
  float wind_compensation_theta_rad = 0.0f;
  float wind_compensation_phi_rad = 0.0f;
  std::array<float, 6> state_x{};
  std::array<float, 3> magneto_debug{};
  template <class F>
  void visit(F& f)
  {
    f(wind_speed_m_s), f(wind_angle_rad), f(wind_compensation_theta_rad), f(wind_compensation_phi_rad), f(state_x);
    f(magneto_debug);
  }
};

struct NavdataKalmanPressure
{
  static constexpr uint16_t kTag = kTagKalmanPressure;
  static constexpr size_t kWireSize = 72;
  float offset_pressure_pa = 0.0f;
  float est_z = 0.0f;
  float est_zdot = 0.0f;
  float est_bias_pwm = 0.0f;
  float est_biais_pression = 0.0f;
  float offset_us = 0.0f;
  float prediction_us = 0.0f;
  float cov_alt = 0.0f;
  float cov_pwm = 0.0f;
  float cov_vitesse = 0.0f;
  int32_t bool_effet_sol = 0;  // bool_t is int32 in the SDK
  float somme_inno = 0.0f;
  int32_t flag_rejet_us = 0;
  float u_multisinus = 0.0f;
  float gaz_altitude = 0.0f;
  int32_t flag_multisinus = 0;
  int32_t flag_multisinus_debut = 0;
  template <class F>
  void visit(F& f)
  {
    f(offset_pressure_pa), f(est_z), f(est_zdot), f(est_bias_pwm), f(est_biais_pression), f(offset_us);
    f(prediction_us), f(cov_alt), f(cov_pwm), f(cov_vitesse), f(bool_effet_sol), f(somme_inno), f(flag_rejet_us);
    f(u_multisinus), f(gaz_altitude), f(flag_multisinus), f(flag_multisinus_debut);
  }
};

struct NavdataHdVideoStream
{
  static constexpr uint16_t kTag = kTagHdVideoStream;
  static constexpr size_t kWireSize = 32;
  uint32_t hdvideo_state = 0;
  uint32_t storage_fifo_nb_packets = 0;
  uint32_t storage_fifo_size = 0;
  uint32_t usbkey_size_kb = 0;
  uint32_t usbkey_freespace_kb = 0;
  uint32_t frame_number = 0;
  uint32_t usbkey_remaining_time_s = 0;
  template <class F>
  void visit(F& f)
  {
    f(hdvideo_state), f(storage_fifo_nb_packets), f(storage_fifo_size), f(usbkey_size_kb), f(usbkey_freespace_kb);
    f(frame_number), f(usbkey_remaining_time_s);
  }
};

struct NavdataWifi
{
  static constexpr uint16_t kTag = kTagWifi;
  static constexpr size_t kWireSize = 8;
  uint32_t link_quality = 0;  // firmware-dependent meaning
  template <class F>
  void visit(F& f)
  {
    f(link_quality);
  }
};

// One navdata packet: header fields plus every block that was present and decoded.
struct NavdataPacket
{
  uint32_t magic = kNavdataMagic;
  uint32_t state = 0;
  uint32_t sequence = 0;
  uint32_t vision_defined = 0;
  uint32_t options_present = 0;  // bit n = block with tag n decoded

  std::optional<NavdataDemo> demo;
  std::optional<NavdataTime> time;
  std::optional<NavdataRawMeasures> raw_measures;
  std::optional<NavdataPhysMeasures> phys_measures;
  std::optional<NavdataEulerAngles> euler_angles;
  std::optional<NavdataReferences> references;
  std::optional<NavdataTrims> trims;
  std::optional<NavdataPwm> pwm;
  std::optional<NavdataAltitude> altitude;
  std::optional<NavdataVision> vision;
  std::optional<NavdataVisionDetect> vision_detect;
  std::optional<NavdataWatchdog> watchdog;
  std::optional<NavdataPressureRaw> pressure_raw;
  std::optional<NavdataMagneto> magneto;
  std::optional<NavdataWindSpeed> wind_speed;
  std::optional<NavdataKalmanPressure> kalman_pressure;
  std::optional<NavdataHdVideoStream> hdvideo_stream;
  std::optional<NavdataWifi> wifi;

  bool hasState(StateBit bit) const
  {
    return (state & bit) != 0;
  }
};

// A block passed through undecoded (its body, without the 4-byte tag/size header).
struct RawNavdataBlock
{
  uint16_t tag = 0;
  std::vector<uint8_t> body;
};

// Outcome of decoding one packet; everything but kOk drops the whole packet.
enum class NavdataStatus : int
{
  kOk = 0,
  kTooShort,               // fewer than 24 bytes
  kTooLong,                // more than 4096 bytes
  kBadMagic,               // header is not 0x55667788
  kBlockHeaderTruncated,   // fewer than 4 bytes left for a block's tag and size
  kBlockZeroSize,          // block size field 0 (invalid: parsing cannot continue)
  kBlockSizeTooSmall,      // block size field 1..3 (smaller than its own header)
  kBlockOverrun,           // block size points past the end of the packet
  kMissingChecksum,        // no checksum block
  kBadChecksumSize,        // checksum block size is not 8
  kTrailingBytes,          // bytes after the checksum block
  kBadChecksum,            // checksum does not match the byte sum
  kSequenceNotIncreasing,  // sequence number not above the last accepted one (NavdataReceiver)
  kCount
};
const char* toString(NavdataStatus status);

// Non-fatal findings about single blocks; the block is skipped, the packet kept.
enum class NavdataBlockIssue : int
{
  kNotDecoded = 0,    // known tag this driver does not decode (e.g. vision_perf)
  kFirmwareSpecific,  // tag 27..31: meaning depends on the firmware
  kUnknownTag,        // tag outside every known table
  kTooShort,          // known tag whose size is below the SDK struct size
  kDuplicate,         // same tag twice in one packet (the first one is kept)
  kCount
};
const char* toString(NavdataBlockIssue issue);

// Counters of decoded packets by status and of block issues.
struct NavdataStats
{
  std::array<uint64_t, static_cast<size_t>(NavdataStatus::kCount)> packets{};
  std::array<uint64_t, static_cast<size_t>(NavdataBlockIssue::kCount)> block_issues{};

  uint64_t count(NavdataStatus s) const
  {
    return packets[static_cast<size_t>(s)];
  }
  uint64_t count(NavdataBlockIssue i) const
  {
    return block_issues[static_cast<size_t>(i)];
  }
  uint64_t dropped() const;
  uint64_t accepted() const
  {
    return count(NavdataStatus::kOk);
  }
};

// Decodes one navdata datagram (no sequence rule). Structure and checksum are verified before any
// block is decoded; each block is read by its own size field; a block longer than the SDK struct
// (firmware-appended fields) is decoded from its prefix. On failure `out` is left unspecified.
NavdataStatus decodeNavdata(const uint8_t* data, size_t size, NavdataPacket& out, NavdataStats* stats = nullptr);

// Decoder plus the sequence rules (docs/PROTOCOL.md §1.4, 4.1): a packet whose sequence number
// is not above the last accepted one is dropped, unless it carries the com-watchdog bit, after
// which the drone restarts its counter, so the expected sequence resets; a bootstrap packet
// numbered below the last one (a rebooted drone) resets it too.
class NavdataReceiver
{
public:
  NavdataStatus receive(const uint8_t* data, size_t size, NavdataPacket& out);
  // Forget the last sequence number (e.g. after the link was lost and the drone may have rebooted).
  void resetSequence()
  {
    have_sequence_ = false;
  }
  const NavdataStats& stats() const
  {
    return stats_;
  }

private:
  NavdataStats stats_;
  bool have_sequence_ = false;
  uint32_t last_sequence_ = 0;
};

// Encodes a packet: header, every present block in tag order with its SDK size, then `extra`
// blocks verbatim (unknown or firmware-specific tags), then the checksum block. The emulator and
// the tests use it; decodeNavdata(encodeNavdata(p)) gives p back.
std::vector<uint8_t> encodeNavdata(const NavdataPacket& packet, const std::vector<RawNavdataBlock>& extra = {});

// Bytes that block `tag`'s field list occupies on the wire, header included (0 for a tag this
// driver does not decode). Must equal the block's kWireSize; a unit test holds them together.
size_t navdataBlockFieldBytes(uint16_t tag);

// The unsigned 32-bit sum of the bytes, the navdata checksum.
uint32_t navdataChecksum(const uint8_t* data, size_t size);

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_NAVDATA_H
