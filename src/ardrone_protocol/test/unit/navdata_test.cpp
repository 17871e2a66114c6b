#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ardrone_protocol/navdata.h"

namespace ardrone_protocol
{
namespace
{
std::vector<uint8_t> readFile(const std::string& name)
{
  std::ifstream in(std::string(ARDRONE_PROTOCOL_TEST_DATA) + "/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << "missing test data " << name;
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void putU16(std::vector<uint8_t>& d, size_t at, uint16_t v)
{
  d[at] = static_cast<uint8_t>(v & 0xFF);
  d[at + 1] = static_cast<uint8_t>(v >> 8);
}

uint32_t getU32(const std::vector<uint8_t>& d, size_t at)
{
  return static_cast<uint32_t>(d[at]) | (static_cast<uint32_t>(d[at + 1]) << 8) |
         (static_cast<uint32_t>(d[at + 2]) << 16) | (static_cast<uint32_t>(d[at + 3]) << 24);
}

// Recomputes the checksum of a packet whose last 8 bytes are the checksum block.
void fixChecksum(std::vector<uint8_t>& d)
{
  const uint32_t cks = navdataChecksum(d.data(), d.size() - 8);
  for (int i = 0; i < 4; ++i)
  {
    d[d.size() - 4 + i] = static_cast<uint8_t>((cks >> (8 * i)) & 0xFF);
  }
}

NavdataStatus decode(const std::vector<uint8_t>& d, NavdataPacket& p, NavdataStats& s)
{
  return decodeNavdata(d.data(), d.size(), p, &s);
}

// The capture's block offsets (tag: offset): demo 16, time 164, raw_measures 172, ..., 27 at 1896,
// checksum at 2112 (2120 bytes in all).
constexpr size_t kDemoOffset = 16;
constexpr size_t kGyrosOffsetsOffset = 270;

TEST(NavdataCapture, DecodesWithAValidChecksum)
{
  const std::vector<uint8_t> d = readFile("navdata.bin");
  ASSERT_EQ(d.size(), 2120u);
  // The checksum is the byte sum of everything before the checksum block.
  EXPECT_EQ(navdataChecksum(d.data(), d.size() - 8), getU32(d, d.size() - 4));
  EXPECT_EQ(getU32(d, d.size() - 4), 46179u);

  NavdataPacket p;
  NavdataStats s;
  ASSERT_EQ(decode(d, p, s), NavdataStatus::kOk);
  EXPECT_EQ(s.accepted(), 1u);
  EXPECT_EQ(s.dropped(), 0u);

  // Header. The drone was on the ground, idle, with the config ACK bit still set and its com
  // watchdog raised (nobody was sending AT commands when this packet was captured).
  EXPECT_EQ(p.magic, kNavdataMagic);
  EXPECT_EQ(p.state, 0x4F8000D0u);
  EXPECT_EQ(p.sequence, 300711u);
  EXPECT_EQ(p.vision_defined, 1u);
  std::vector<int> bits;
  for (int b = 0; b < 32; ++b)
  {
    if (p.state & (1u << b))
    {
      bits.push_back(b);
    }
  }
  EXPECT_EQ(bits, (std::vector<int>{4, 6, 7, 23, 24, 25, 26, 27, 30}));
  EXPECT_FALSE(p.hasState(kStateFlying));
  EXPECT_TRUE(p.hasState(kStateCommandAck));
  EXPECT_TRUE(p.hasState(kStateComWatchdog));
  EXPECT_FALSE(p.hasState(kStateNavdataBootstrap));
  EXPECT_FALSE(p.hasState(kStateNavdataDemo));  // full navdata: every block present
  EXPECT_FALSE(p.hasState(kStateEmergency));
  EXPECT_STREQ(stateBitName(30), "com_watchdog");

  // Every block this driver decodes is present; gyros_offsets etc. are skipped, tag 27 (gps on a
  // 2.4.x firmware, 216 bytes, not the SDK's 12-byte zimmu_3000) is firmware-specific.
  const uint32_t expected_mask = (1u << 0) | (1u << 1) | (1u << 2) | (1u << 3) | (1u << 5) | (1u << 6) | (1u << 7) |
                                 (1u << 9) | (1u << 10) | (1u << 13) | (1u << 16) | (1u << 17) | (1u << 21) |
                                 (1u << 22) | (1u << 23) | (1u << 24) | (1u << 25) | (1u << 26);
  EXPECT_EQ(p.options_present, expected_mask);
  EXPECT_EQ(s.count(NavdataBlockIssue::kNotDecoded), 9u);  // tags 4, 8, 11, 12, 14, 15, 18, 19, 20
  EXPECT_EQ(s.count(NavdataBlockIssue::kFirmwareSpecific), 1u);
  EXPECT_EQ(s.count(NavdataBlockIssue::kUnknownTag), 0u);

  // demo: landed (major state 2), battery half full, within 3 deg of level, at rest.
  ASSERT_TRUE(p.demo.has_value());
  EXPECT_EQ(p.demo->ctrl_state, 0x20000u);
  EXPECT_EQ(p.demo->ctrl_state >> 16, kCtrlLanded);
  EXPECT_EQ(p.demo->battery_percent, 50u);
  EXPECT_FLOAT_EQ(p.demo->theta_mdeg, 2974.0f);
  EXPECT_FLOAT_EQ(p.demo->phi_mdeg, 550.0f);
  EXPECT_FLOAT_EQ(p.demo->psi_mdeg, 1933.0f);
  EXPECT_EQ(p.demo->altitude_mm, 0);  // on the ground
  EXPECT_NEAR(p.demo->vx_mm_s, 0.05853077, 1e-7);
  EXPECT_NEAR(p.demo->vy_mm_s, -0.88179791, 1e-7);
  EXPECT_FLOAT_EQ(p.demo->vz_mm_s, 0.0f);
  EXPECT_EQ(p.demo->detection_camera_type, 3u);
  EXPECT_NEAR(p.demo->drone_camera_rot[0], 0.99808425, 1e-7);
  EXPECT_FLOAT_EQ(p.demo->drone_camera_trans[2], -243.0f);

  // time: 362.979125 s since boot.
  ASSERT_TRUE(p.time.has_value());
  EXPECT_EQ(p.time->time_raw, 0x2D4EF0B5u);
  EXPECT_NEAR(droneTimeSeconds(p.time->time_raw), 362.979125, 1e-9);

  // raw_measures: 11.686 V (a 3-cell LiPo at half charge), raw sonar 243 mm.
  ASSERT_TRUE(p.raw_measures.has_value());
  EXPECT_EQ(p.raw_measures->raw_accs, (std::array<uint16_t, 3>{2040, 2036, 2528}));
  EXPECT_EQ(p.raw_measures->raw_gyros, (std::array<int16_t, 3>{-23, 15, 0}));
  EXPECT_EQ(p.raw_measures->vbat_raw_mv, 11686u);
  EXPECT_EQ(p.raw_measures->us_association_echo, 3758u);
  EXPECT_EQ(p.raw_measures->us_courbe_temps, 21423u);
  EXPECT_EQ(p.raw_measures->us_courbe_ref, 120u);
  EXPECT_EQ(p.raw_measures->flag_echo_ini, 1u);
  EXPECT_EQ(p.raw_measures->nb_echo, 1u);
  EXPECT_EQ(p.raw_measures->sum_echo, 3539193u);
  EXPECT_EQ(p.raw_measures->alt_temp_raw_mm, 243);
  EXPECT_EQ(p.raw_measures->gradient, 41);

  // phys_measures: gravity along drone +z (down) reads -942.5 mg; |a| = 0.946 g; gyros < 0.2 deg/s.
  ASSERT_TRUE(p.phys_measures.has_value());
  const auto& a = p.phys_measures->phys_accs_mg;
  EXPECT_NEAR(a[0], 80.297096, 1e-5);
  EXPECT_NEAR(a[1], -33.318604, 1e-5);
  EXPECT_NEAR(a[2], -942.52832, 1e-4);
  EXPECT_NEAR(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 946.5, 0.1);
  EXPECT_NEAR(p.phys_measures->phys_gyros_deg_s[0], -0.11236488, 1e-7);
  EXPECT_NEAR(p.phys_measures->phys_gyros_deg_s[1], 0.06872135, 1e-7);
  EXPECT_NEAR(p.phys_measures->phys_gyros_deg_s[2], 0.06200998, 1e-7);
  EXPECT_NEAR(p.phys_measures->accs_temp_k, 45.309303, 1e-5);
  EXPECT_EQ(p.phys_measures->gyro_temp, 55738u);

  // Accelerometer-derived attitude (4.9 deg pitch) and the trims.
  ASSERT_TRUE(p.euler_angles.has_value());
  EXPECT_FLOAT_EQ(p.euler_angles->theta_a_mdeg, 4866.0f);
  EXPECT_FLOAT_EQ(p.euler_angles->phi_a_mdeg, 2024.0f);
  ASSERT_TRUE(p.trims.has_value());
  EXPECT_NEAR(p.trims->euler_angles_trim_theta_mdeg, 3028.916, 1e-3);
  EXPECT_NEAR(p.trims->euler_angles_trim_phi_mdeg, 1544.318, 1e-3);
  ASSERT_TRUE(p.references.has_value());
  EXPECT_EQ(p.references->ref_theta_mdeg, 0);

  // Motors off; the saturation flags all set.
  ASSERT_TRUE(p.pwm.has_value());
  EXPECT_EQ(p.pwm->motor, (std::array<uint8_t, 4>{0, 0, 0, 0}));
  EXPECT_EQ(p.pwm->sat_motor, (std::array<uint8_t, 4>{255, 255, 255, 255}));
  EXPECT_EQ(p.pwm->current_motor_ma, (std::array<uint16_t, 4>{0, 0, 0, 0}));

  // altitude: the sonar's 243 mm (its reading when landed) in both vision and raw altitude.
  ASSERT_TRUE(p.altitude.has_value());
  EXPECT_EQ(p.altitude->altitude_vision_mm, 243);
  EXPECT_EQ(p.altitude->altitude_raw_mm, 243);
  EXPECT_EQ(p.altitude->altitude_ref_mm, 0);
  EXPECT_FLOAT_EQ(p.altitude->altitude_vz_mm_s, 0.0f);

  // vision: capture attitude in rad equals the demo attitude (2.974 deg = 0.0519 rad), body
  // velocity equals demo vx/vy.
  ASSERT_TRUE(p.vision.has_value());
  EXPECT_EQ(p.vision->vision_state, 2u);
  EXPECT_NEAR(p.vision->theta_capture_rad, 2.974 * M_PI / 180.0, 1e-4);
  EXPECT_NEAR(p.vision->psi_capture_rad, 1.933 * M_PI / 180.0, 1e-4);
  EXPECT_EQ(p.vision->altitude_capture, 243);
  EXPECT_EQ(p.vision->time_capture_ms, 362969u);
  EXPECT_NEAR(p.vision->body_v_mm_s[1], -0.88172805, 1e-7);

  ASSERT_TRUE(p.vision_detect.has_value());
  EXPECT_EQ(p.vision_detect->nb_detected, 0u);
  ASSERT_TRUE(p.watchdog.has_value());
  EXPECT_EQ(p.watchdog->watchdog, 4822);

  // pressure_raw: 101586 Pa (sea level), board at 43.5 deg C.
  ASSERT_TRUE(p.pressure_raw.has_value());
  EXPECT_EQ(p.pressure_raw->up, 39148);
  EXPECT_EQ(p.pressure_raw->ut, 32556);
  EXPECT_EQ(p.pressure_raw->temperature_0p1_c, 435);
  EXPECT_EQ(p.pressure_raw->pressure_pa, 101586);

  // magneto: |B| = 351 mG = 35 uT, inside Earth's 25..65 uT; the fused heading equals demo psi.
  ASSERT_TRUE(p.magneto.has_value());
  EXPECT_EQ(p.magneto->m_raw, (std::array<int16_t, 3>{30, -56, 80}));
  const auto& m = p.magneto->magneto_raw_mg;
  EXPECT_FLOAT_EQ(m[0], 189.0f);
  EXPECT_FLOAT_EQ(m[1], -100.8984375f);
  EXPECT_FLOAT_EQ(m[2], -278.4375f);
  EXPECT_NEAR(std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]), 351.3, 0.1);
  EXPECT_NEAR(p.magneto->magneto_rectified_mg[2], -287.18158, 1e-4);
  EXPECT_NEAR(p.magneto->heading_fusion_unwrapped_deg, 1.9333557, 1e-6);
  EXPECT_NEAR(p.magneto->heading_fusion_unwrapped_deg, p.demo->psi_mdeg / 1000.0, 1e-3);
  EXPECT_EQ(p.magneto->magneto_calibration_ok, 1u);
  EXPECT_EQ(p.magneto->magneto_state, 2u);
  EXPECT_NEAR(p.magneto->magneto_radius_mg, 387.31146, 1e-4);

  ASSERT_TRUE(p.wind_speed.has_value());
  EXPECT_FLOAT_EQ(p.wind_speed->wind_speed_m_s, 0.0f);
  EXPECT_NEAR(p.wind_speed->state_x[0], 0.05845191, 1e-7);

  // kalman_pressure: the int32 bool_effet_sol (ground effect: on the ground) keeps later fields aligned.
  ASSERT_TRUE(p.kalman_pressure.has_value());
  EXPECT_FLOAT_EQ(p.kalman_pressure->offset_pressure_pa, 101580.0f);
  EXPECT_NEAR(p.kalman_pressure->cov_pwm, 0.68062574, 1e-7);
  EXPECT_EQ(p.kalman_pressure->bool_effet_sol, 1);
  EXPECT_EQ(p.kalman_pressure->flag_rejet_us, 0);

  ASSERT_TRUE(p.hdvideo_stream.has_value());
  EXPECT_EQ(p.hdvideo_stream->frame_number, 0u);
  ASSERT_TRUE(p.wifi.has_value());
  EXPECT_EQ(p.wifi->link_quality, 0u);
}

TEST(NavdataLayout, FieldListsMatchTheSdkStructSizes)
{
  const std::pair<uint16_t, size_t> sizes[] = {
      {kTagDemo, 148},         {kTagTime, 8},        {kTagRawMeasures, 52},   {kTagPhysMeasures, 46},
      {kTagEulerAngles, 12},   {kTagReferences, 88}, {kTagTrims, 16},         {kTagPwm, 76},
      {kTagAltitude, 56},      {kTagVision, 92},     {kTagVisionDetect, 328}, {kTagWatchdog, 8},
      {kTagPressureRaw, 18},   {kTagMagneto, 75},    {kTagWindSpeed, 56},     {kTagKalmanPressure, 72},
      {kTagHdVideoStream, 32}, {kTagWifi, 8},
  };
  for (const auto& t : sizes)
  {
    EXPECT_EQ(navdataBlockFieldBytes(t.first), t.second) << "tag " << t.first;
  }
  EXPECT_EQ(navdataBlockFieldBytes(kTagVisionPerf), 0u);
}

TEST(NavdataEncoder, RoundTripsTheCapture)
{
  const std::vector<uint8_t> d = readFile("navdata.bin");
  NavdataPacket p;
  NavdataStats s;
  ASSERT_EQ(decode(d, p, s), NavdataStatus::kOk);
  // Re-encode, passing a firmware-specific block through undecoded.
  const std::vector<uint8_t> e = encodeNavdata(p, {RawNavdataBlock{27, std::vector<uint8_t>(212, 0xAB)}});
  // 16 header + the 18 SDK-sized blocks + 216 + 8 checksum.
  EXPECT_EQ(e.size(),
            16u + 148 + 8 + 52 + 46 + 12 + 88 + 16 + 76 + 56 + 92 + 328 + 8 + 18 + 75 + 56 + 72 + 32 + 8 + 216 + 8);
  NavdataPacket q;
  NavdataStats s2;
  ASSERT_EQ(decode(e, q, s2), NavdataStatus::kOk);
  EXPECT_EQ(s2.count(NavdataBlockIssue::kFirmwareSpecific), 1u);
  EXPECT_EQ(q.state, p.state);
  EXPECT_EQ(q.sequence, p.sequence);
  EXPECT_EQ(q.options_present, p.options_present);
  // Encoding is exact: a second round trip is byte-identical.
  EXPECT_EQ(encodeNavdata(q, {RawNavdataBlock{27, std::vector<uint8_t>(212, 0xAB)}}), e);
  // Each encoded block carries the capture's bytes for that block.
  EXPECT_TRUE(std::equal(d.begin() + kDemoOffset, d.begin() + kDemoOffset + 148, e.begin() + 16));
  EXPECT_EQ(q.magneto->heading_fusion_unwrapped_deg, p.magneto->heading_fusion_unwrapped_deg);
  EXPECT_EQ(q.kalman_pressure->flag_multisinus_debut, p.kalman_pressure->flag_multisinus_debut);
  EXPECT_EQ(q.vision_detect->camera_source, p.vision_detect->camera_source);
}

TEST(NavdataEncoder, BootstrapPacketIs24Bytes)
{
  NavdataPacket p;
  p.state = kStateNavdataBootstrap | kStateCommandAck;
  p.sequence = 7;
  const std::vector<uint8_t> e = encodeNavdata(p);
  ASSERT_EQ(e.size(), 24u);
  EXPECT_EQ(e[0], 0x88);
  EXPECT_EQ(e[3], 0x55);
  EXPECT_EQ(e[16], 0xFF);
  EXPECT_EQ(e[17], 0xFF);
  EXPECT_EQ(e[18], 0x08);
  NavdataPacket q;
  NavdataStats s;
  ASSERT_EQ(decode(e, q, s), NavdataStatus::kOk);
  EXPECT_EQ(q.options_present, 0u);
  EXPECT_TRUE(q.hasState(kStateNavdataBootstrap));
  EXPECT_FALSE(q.demo.has_value());
}

TEST(NavdataMalformed, TruncatedPacketsAreDroppedAndCounted)
{
  const std::vector<uint8_t> d = readFile("navdata.bin");
  NavdataStats s;
  NavdataPacket p;
  for (size_t n = 0; n < d.size(); ++n)
  {
    const std::vector<uint8_t> cut(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE(decode(cut, p, s), NavdataStatus::kOk) << "prefix of " << n << " bytes accepted";
  }
  EXPECT_EQ(s.accepted(), 0u);
  EXPECT_EQ(s.dropped(), d.size());
  EXPECT_EQ(s.count(NavdataStatus::kTooShort), 24u);  // 0..23 bytes
  // A prefix ends inside a block (overrun), right after one (no checksum), or 1..3 bytes into a
  // block header (truncated header).
  EXPECT_EQ(s.count(NavdataStatus::kBlockHeaderTruncated), 3u * 28);
  EXPECT_EQ(s.count(NavdataStatus::kMissingChecksum), 28u);
  EXPECT_EQ(s.count(NavdataStatus::kBlockOverrun), d.size() - 24 - 3 * 28 - 28);
}

TEST(NavdataMalformed, EveryCorruptionHasItsCounter)
{
  const std::vector<uint8_t> good = readFile("navdata.bin");
  NavdataPacket p;
  NavdataStats s;

  std::vector<uint8_t> d = good;
  d[500] ^= 0x01;  // one bit flipped in the middle
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBadChecksum);

  d = good;
  d[0] = 0x87;
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBadMagic);

  d = good;
  putU16(d, kDemoOffset + 2, 0xFFF0);  // demo size points far past the end
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBlockOverrun);

  d = good;
  putU16(d, kDemoOffset + 2, 0);
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBlockZeroSize);

  d = good;
  putU16(d, kDemoOffset + 2, 3);
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBlockSizeTooSmall);

  d = good;
  putU16(d, d.size() - 6, 12);  // checksum block claims 12 bytes
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBlockOverrun);

  d = good;
  d.insert(d.end() - 8, {0xFF, 0xFF, 0x0C, 0x00, 0, 0, 0, 0});  // a 12-byte "checksum" block
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kBadChecksumSize);

  d = good;
  d.push_back(0x00);  // a byte after the checksum block
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kTrailingBytes);

  d = std::vector<uint8_t>(4100, 0);
  EXPECT_EQ(decode(d, p, s), NavdataStatus::kTooLong);

  EXPECT_EQ(s.accepted(), 0u);
  EXPECT_EQ(s.dropped(), 9u);
  for (NavdataStatus st : {NavdataStatus::kBadChecksum, NavdataStatus::kBadMagic, NavdataStatus::kBlockZeroSize,
                           NavdataStatus::kBlockSizeTooSmall, NavdataStatus::kBadChecksumSize,
                           NavdataStatus::kTrailingBytes, NavdataStatus::kTooLong})
  {
    EXPECT_EQ(s.count(st), 1u) << toString(st);
  }
  EXPECT_EQ(s.count(NavdataStatus::kBlockOverrun), 2u);
}

TEST(NavdataMalformed, BadBlocksInsideAGoodPacketAreSkippedAndCounted)
{
  const std::vector<uint8_t> good = readFile("navdata.bin");
  NavdataPacket p;
  NavdataStats s;

  // An unknown tag (ardrone_autonomy issue #69 saw "Tag 43150") is skipped by its size.
  std::vector<uint8_t> d = good;
  putU16(d, kGyrosOffsetsOffset, 43150);
  fixChecksum(d);
  ASSERT_EQ(decode(d, p, s), NavdataStatus::kOk);
  EXPECT_EQ(s.count(NavdataBlockIssue::kUnknownTag), 1u);
  EXPECT_TRUE(p.euler_angles.has_value());  // the block after it is still found

  // A known tag shorter than its SDK struct: skipped, the packet kept.
  NavdataPacket small;
  small.sequence = 5;
  small.demo = NavdataDemo{};
  small.time = NavdataTime{};
  std::vector<uint8_t> e = encodeNavdata(small);
  putU16(e, 16 + 2, 100);              // demo now claims 100 bytes...
  putU16(e, 16 + 100, kTagTime);       // ...so a block header is expected at 116
  putU16(e, 16 + 102, 148 - 100 + 8);  // and spans to the time block's end
  fixChecksum(e);
  NavdataStats s2;
  ASSERT_EQ(decode(e, p, s2), NavdataStatus::kOk);
  EXPECT_EQ(s2.count(NavdataBlockIssue::kTooShort), 1u);
  EXPECT_FALSE(p.demo.has_value());
  EXPECT_TRUE(p.time.has_value());

  // Firmware-appended fields: a longer demo block is decoded from its prefix.
  NavdataPacket longer;
  longer.demo = NavdataDemo{};
  longer.demo->battery_percent = 77;
  std::vector<uint8_t> f = encodeNavdata(longer);
  f.insert(f.begin() + 16 + 148, {1, 2, 3, 4});
  putU16(f, 16 + 2, 152);
  fixChecksum(f);
  ASSERT_EQ(decode(f, p, s), NavdataStatus::kOk);
  ASSERT_TRUE(p.demo.has_value());
  EXPECT_EQ(p.demo->battery_percent, 77u);

  // The same tag twice: the first one is kept.
  NavdataPacket twice;
  twice.demo = NavdataDemo{};
  twice.demo->battery_percent = 11;
  NavdataPacket other;
  other.demo = NavdataDemo{};
  other.demo->battery_percent = 99;
  std::vector<uint8_t> a = encodeNavdata(twice);
  const std::vector<uint8_t> b = encodeNavdata(other);
  a.insert(a.end() - 8, b.begin() + 16, b.end() - 8);
  fixChecksum(a);
  NavdataStats s3;
  ASSERT_EQ(decode(a, p, s3), NavdataStatus::kOk);
  EXPECT_EQ(s3.count(NavdataBlockIssue::kDuplicate), 1u);
  EXPECT_EQ(p.demo->battery_percent, 11u);
}

TEST(NavdataReceiver, SequenceRules)
{
  NavdataReceiver r;
  NavdataPacket p;
  auto packet = [](uint32_t seq, uint32_t state)
  {
    NavdataPacket q;
    q.sequence = seq;
    q.state = state;
    return encodeNavdata(q);
  };
  auto feed = [&](const std::vector<uint8_t>& d) { return r.receive(d.data(), d.size(), p); };

  EXPECT_EQ(feed(packet(10, 0)), NavdataStatus::kOk);
  EXPECT_EQ(feed(packet(10, 0)), NavdataStatus::kSequenceNotIncreasing);
  EXPECT_EQ(feed(packet(9, 0)), NavdataStatus::kSequenceNotIncreasing);
  EXPECT_EQ(feed(packet(11, 0)), NavdataStatus::kOk);
  EXPECT_EQ(p.sequence, 11u);
  // After a com-watchdog event the drone restarts its counter: accepted.
  EXPECT_EQ(feed(packet(1, kStateComWatchdog)), NavdataStatus::kOk);
  EXPECT_EQ(feed(packet(2, 0)), NavdataStatus::kOk);
  EXPECT_EQ(feed(packet(2, 0)), NavdataStatus::kSequenceNotIncreasing);
  r.resetSequence();
  EXPECT_EQ(feed(packet(1, 0)), NavdataStatus::kOk);
  // A rebooted drone: bootstrap from sequence 1 again, even with its watchdog bit already clear;
  // a repeated bootstrap packet is still a duplicate.
  EXPECT_EQ(feed(packet(40, 0)), NavdataStatus::kOk);
  EXPECT_EQ(feed(packet(1, kStateNavdataBootstrap)), NavdataStatus::kOk);
  EXPECT_EQ(feed(packet(1, kStateNavdataBootstrap)), NavdataStatus::kSequenceNotIncreasing);
  EXPECT_EQ(feed(packet(2, 0)), NavdataStatus::kOk);
  std::vector<uint8_t> bad = packet(50, 0);
  bad[8] ^= 0x01;
  EXPECT_EQ(feed(bad), NavdataStatus::kBadChecksum);
  EXPECT_EQ(r.stats().accepted(), 8u);
  EXPECT_EQ(r.stats().count(NavdataStatus::kSequenceNotIncreasing), 4u);
  EXPECT_EQ(r.stats().count(NavdataStatus::kBadChecksum), 1u);
  EXPECT_EQ(r.stats().dropped(), 5u);
}

TEST(NavdataTime, EncodesElevenBitSecondsAndTwentyOneBitMicroseconds)
{
  EXPECT_DOUBLE_EQ(droneTimeSeconds((5u << 21) | 250000u), 5.25);
  EXPECT_EQ(droneTimeRaw(5.25), (5u << 21) | 250000u);
  EXPECT_EQ(droneTimeRaw(2048.5), droneTimeRaw(0.5));  // wraps every 2048 s
  EXPECT_NEAR(droneTimeSeconds(droneTimeRaw(1234.567891)), 1234.567891, 1e-6);
  EXPECT_EQ(droneTimeRaw(-1.0), 0u);
}

}  // namespace
}  // namespace ardrone_protocol
