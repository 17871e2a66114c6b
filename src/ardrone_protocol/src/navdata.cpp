#include "ardrone_protocol/navdata.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "ardrone_protocol/little_endian.h"

namespace ardrone_protocol
{
namespace
{
// Reads little-endian scalars in wire order; the caller guarantees the block holds kWireSize bytes.
struct FieldReader
{
  const uint8_t* p;
  size_t offset;

  template <class T>
  void operator()(T& v)
  {
    static_assert(std::is_arithmetic<T>::value, "scalar field");
    if constexpr (sizeof(T) == 1)
    {
      v = static_cast<T>(p[offset]);
    }
    else if constexpr (sizeof(T) == 2)
    {
      const uint16_t u = loadU16(p + offset);
      std::memcpy(&v, &u, 2);
    }
    else
    {
      static_assert(sizeof(T) == 4, "navdata fields are 1, 2 or 4 bytes");
      const uint32_t u = loadU32(p + offset);
      std::memcpy(&v, &u, 4);
    }
    offset += sizeof(T);
  }
  template <class T, size_t N>
  void operator()(std::array<T, N>& a)
  {
    for (T& v : a)
    {
      (*this)(v);
    }
  }
};

struct FieldWriter
{
  std::vector<uint8_t>* out;

  template <class T>
  void operator()(T& v)
  {
    static_assert(std::is_arithmetic<T>::value, "scalar field");
    const size_t at = out->size();
    out->resize(at + sizeof(T));
    uint8_t* p = out->data() + at;
    if constexpr (sizeof(T) == 1)
    {
      p[0] = static_cast<uint8_t>(v);
    }
    else if constexpr (sizeof(T) == 2)
    {
      uint16_t u = 0;
      std::memcpy(&u, &v, 2);
      storeU16(p, u);
    }
    else
    {
      uint32_t u = 0;
      std::memcpy(&u, &v, 4);
      storeU32(p, u);
    }
  }
  template <class T, size_t N>
  void operator()(std::array<T, N>& a)
  {
    for (T& v : a)
    {
      (*this)(v);
    }
  }
};

struct FieldSizer
{
  size_t bytes = 0;
  template <class T>
  void operator()(T&)
  {
    bytes += sizeof(T);
  }
  template <class T, size_t N>
  void operator()(std::array<T, N>&)
  {
    bytes += sizeof(T) * N;
  }
};

template <class B>
size_t fieldBytes()
{
  B b;
  FieldSizer s;
  b.visit(s);
  return s.bytes;
}

void issue(NavdataStats* stats, NavdataBlockIssue i)
{
  if (stats != nullptr)
  {
    ++stats->block_issues[static_cast<size_t>(i)];
  }
}

NavdataStatus fail(NavdataStats* stats, NavdataStatus s)
{
  if (stats != nullptr)
  {
    ++stats->packets[static_cast<size_t>(s)];
  }
  return s;
}

// Decodes block B from `block` (starting at its 4-byte tag/size header), `size` bytes long.
template <class B>
void decodeBlock(const uint8_t* block, size_t size, std::optional<B>& slot, uint32_t& present, NavdataStats* stats)
{
  if (slot.has_value())
  {
    issue(stats, NavdataBlockIssue::kDuplicate);
    return;
  }
  if (size < B::kWireSize)
  {
    issue(stats, NavdataBlockIssue::kTooShort);
    return;
  }
  B b;
  FieldReader r{block, 4};
  b.visit(r);
  slot = b;
  present |= 1u << B::kTag;
}

template <class B>
void encodeBlock(const std::optional<B>& slot, std::vector<uint8_t>& out)
{
  if (!slot.has_value())
  {
    return;
  }
  const size_t at = out.size();
  out.resize(at + 4);
  storeU16(out.data() + at, B::kTag);
  storeU16(out.data() + at + 2, static_cast<uint16_t>(B::kWireSize));
  B copy = *slot;
  FieldWriter w{&out};
  copy.visit(w);
}

bool isKnownUndecodedTag(uint16_t tag)
{
  switch (tag)
  {
    case kTagGyrosOffsets:
    case kTagRcReferences:
    case kTagVisionRaw:
    case kTagVisionOf:
    case kTagVisionPerf:
    case kTagTrackersSend:
    case kTagAdcDataFrame:
    case kTagVideoStream:
    case kTagGames:
      return true;
    default:
      return false;
  }
}

void decodeOption(uint16_t tag, const uint8_t* block, size_t size, NavdataPacket& p, NavdataStats* stats)
{
  uint32_t& m = p.options_present;
  switch (tag)
  {
    case kTagDemo:
      return decodeBlock(block, size, p.demo, m, stats);
    case kTagTime:
      return decodeBlock(block, size, p.time, m, stats);
    case kTagRawMeasures:
      return decodeBlock(block, size, p.raw_measures, m, stats);
    case kTagPhysMeasures:
      return decodeBlock(block, size, p.phys_measures, m, stats);
    case kTagEulerAngles:
      return decodeBlock(block, size, p.euler_angles, m, stats);
    case kTagReferences:
      return decodeBlock(block, size, p.references, m, stats);
    case kTagTrims:
      return decodeBlock(block, size, p.trims, m, stats);
    case kTagPwm:
      return decodeBlock(block, size, p.pwm, m, stats);
    case kTagAltitude:
      return decodeBlock(block, size, p.altitude, m, stats);
    case kTagVision:
      return decodeBlock(block, size, p.vision, m, stats);
    case kTagVisionDetect:
      return decodeBlock(block, size, p.vision_detect, m, stats);
    case kTagWatchdog:
      return decodeBlock(block, size, p.watchdog, m, stats);
    case kTagPressureRaw:
      return decodeBlock(block, size, p.pressure_raw, m, stats);
    case kTagMagneto:
      return decodeBlock(block, size, p.magneto, m, stats);
    case kTagWindSpeed:
      return decodeBlock(block, size, p.wind_speed, m, stats);
    case kTagKalmanPressure:
      return decodeBlock(block, size, p.kalman_pressure, m, stats);
    case kTagHdVideoStream:
      return decodeBlock(block, size, p.hdvideo_stream, m, stats);
    case kTagWifi:
      return decodeBlock(block, size, p.wifi, m, stats);
    default:
      break;
  }
  if (isKnownUndecodedTag(tag))
  {
    issue(stats, NavdataBlockIssue::kNotDecoded);
  }
  else if (tag >= kNavdataFirstFirmwareSpecificTag && tag <= kNavdataLastFirmwareSpecificTag)
  {
    issue(stats, NavdataBlockIssue::kFirmwareSpecific);
  }
  else
  {
    issue(stats, NavdataBlockIssue::kUnknownTag);
  }
}
}  // namespace

const char* stateBitName(int bit)
{
  static constexpr const char* kNames[32] = {
      "flying",
      "video_enabled",
      "vision_enabled",
      "angular_speed_control",
      "altitude_control",
      "user_feedback_start",
      "command_ack",
      "camera_ready",
      "travelling",
      "usb_ready",
      "navdata_demo",
      "navdata_bootstrap",
      "motors_problem",
      "com_lost",
      "software_fault",
      "battery_low",
      "user_emergency",
      "timer_elapsed",
      "magneto_needs_calibration",
      "angles_out_of_range",
      "wind_too_strong",
      "ultrasound_deaf",
      "cutout",
      "pic_version_ok",
      "atcodec_thread_on",
      "navdata_thread_on",
      "video_thread_on",
      "acq_thread_on",
      "ctrl_watchdog",
      "adc_watchdog",
      "com_watchdog",
      "emergency",
  };
  if (bit < 0 || bit >= 32)
  {
    return "invalid";
  }
  return kNames[bit];
}

double droneTimeSeconds(uint32_t raw)
{
  return static_cast<double>(raw >> 21) + static_cast<double>(raw & 0x1FFFFFu) * 1e-6;
}

uint32_t droneTimeRaw(double seconds)
{
  if (!std::isfinite(seconds) || seconds < 0.0)
  {
    return 0;
  }
  const double wrapped = std::fmod(seconds, 2048.0);
  uint32_t whole = static_cast<uint32_t>(wrapped);
  uint32_t micro = static_cast<uint32_t>(std::lround((wrapped - whole) * 1e6));
  if (micro >= 1000000u)
  {
    micro -= 1000000u;
    whole = (whole + 1) % 2048u;
  }
  return (whole << 21) | micro;
}

const char* toString(NavdataStatus status)
{
  switch (status)
  {
    case NavdataStatus::kOk:
      return "ok";
    case NavdataStatus::kTooShort:
      return "too_short";
    case NavdataStatus::kTooLong:
      return "too_long";
    case NavdataStatus::kBadMagic:
      return "bad_magic";
    case NavdataStatus::kBlockHeaderTruncated:
      return "block_header_truncated";
    case NavdataStatus::kBlockZeroSize:
      return "block_zero_size";
    case NavdataStatus::kBlockSizeTooSmall:
      return "block_size_too_small";
    case NavdataStatus::kBlockOverrun:
      return "block_overrun";
    case NavdataStatus::kMissingChecksum:
      return "missing_checksum";
    case NavdataStatus::kBadChecksumSize:
      return "bad_checksum_size";
    case NavdataStatus::kTrailingBytes:
      return "trailing_bytes";
    case NavdataStatus::kBadChecksum:
      return "bad_checksum";
    case NavdataStatus::kSequenceNotIncreasing:
      return "sequence_not_increasing";
    case NavdataStatus::kCount:
      break;
  }
  return "unknown";
}

const char* toString(NavdataBlockIssue i)
{
  switch (i)
  {
    case NavdataBlockIssue::kNotDecoded:
      return "block_not_decoded";
    case NavdataBlockIssue::kFirmwareSpecific:
      return "block_firmware_specific";
    case NavdataBlockIssue::kUnknownTag:
      return "block_unknown_tag";
    case NavdataBlockIssue::kTooShort:
      return "block_too_short";
    case NavdataBlockIssue::kDuplicate:
      return "block_duplicate";
    case NavdataBlockIssue::kCount:
      break;
  }
  return "unknown";
}

uint64_t NavdataStats::dropped() const
{
  uint64_t total = 0;
  for (size_t i = 1; i < packets.size(); ++i)
  {
    total += packets[i];
  }
  return total;
}

uint32_t navdataChecksum(const uint8_t* data, size_t size)
{
  uint32_t sum = 0;
  for (size_t i = 0; i < size; ++i)
  {
    sum += data[i];
  }
  return sum;
}

NavdataStatus decodeNavdata(const uint8_t* data, size_t size, NavdataPacket& out, NavdataStats* stats)
{
  if (size < kNavdataMinBytes)
  {
    return fail(stats, NavdataStatus::kTooShort);
  }
  if (size > kNavdataMaxBytes)
  {
    return fail(stats, NavdataStatus::kTooLong);
  }
  const uint32_t magic = loadU32(data);
  if (magic != kNavdataMagic && magic != kNavdataMagicAlt)
  {
    return fail(stats, NavdataStatus::kBadMagic);
  }
  // Pass 1: walk the block chain by its size fields and verify the checksum.
  size_t offset = kNavdataHeaderBytes;
  bool have_checksum = false;
  while (offset < size)
  {
    if (size - offset < 4)
    {
      return fail(stats, NavdataStatus::kBlockHeaderTruncated);
    }
    const uint16_t tag = loadU16(data + offset);
    const uint16_t block_size = loadU16(data + offset + 2);
    if (block_size == 0)
    {
      return fail(stats, NavdataStatus::kBlockZeroSize);
    }
    if (block_size < 4)
    {
      return fail(stats, NavdataStatus::kBlockSizeTooSmall);
    }
    if (block_size > size - offset)
    {
      return fail(stats, NavdataStatus::kBlockOverrun);
    }
    if (tag == kNavdataChecksumTag)
    {
      if (block_size != kNavdataChecksumBlockBytes)
      {
        return fail(stats, NavdataStatus::kBadChecksumSize);
      }
      if (offset + block_size != size)
      {
        return fail(stats, NavdataStatus::kTrailingBytes);
      }
      if (loadU32(data + offset + 4) != navdataChecksum(data, offset))
      {
        return fail(stats, NavdataStatus::kBadChecksum);
      }
      have_checksum = true;
      break;
    }
    offset += block_size;
  }
  if (!have_checksum)
  {
    return fail(stats, NavdataStatus::kMissingChecksum);
  }
  // Pass 2: decode the option blocks (the chain is known to be sound).
  out = NavdataPacket{};
  out.magic = magic;
  out.state = loadU32(data + 4);
  out.sequence = loadU32(data + 8);
  out.vision_defined = loadU32(data + 12);
  offset = kNavdataHeaderBytes;
  while (true)
  {
    const uint16_t tag = loadU16(data + offset);
    const uint16_t block_size = loadU16(data + offset + 2);
    if (tag == kNavdataChecksumTag)
    {
      break;
    }
    decodeOption(tag, data + offset, block_size, out, stats);
    offset += block_size;
  }
  return fail(stats, NavdataStatus::kOk);
}

NavdataStatus NavdataReceiver::receive(const uint8_t* data, size_t size, NavdataPacket& out)
{
  NavdataPacket packet;
  NavdataStats scratch;
  const NavdataStatus status = decodeNavdata(data, size, packet, &scratch);
  if (status != NavdataStatus::kOk)
  {
    ++stats_.packets[static_cast<size_t>(status)];
    return status;
  }
  // A rebooted drone starts over at sequence 1 in bootstrap mode, and its com-watchdog bit may
  // already be clear again by then: a bootstrap packet below the last sequence restarts the rule too.
  const bool rebooted =
      (packet.state & kStateNavdataBootstrap) != 0 && have_sequence_ && packet.sequence < last_sequence_;
  if ((packet.state & kStateComWatchdog) != 0 || rebooted)
  {
    have_sequence_ = false;
  }
  if (have_sequence_ && packet.sequence <= last_sequence_)
  {
    ++stats_.packets[static_cast<size_t>(NavdataStatus::kSequenceNotIncreasing)];
    return NavdataStatus::kSequenceNotIncreasing;
  }
  have_sequence_ = true;
  last_sequence_ = packet.sequence;
  for (size_t i = 0; i < stats_.packets.size(); ++i)
  {
    stats_.packets[i] += scratch.packets[i];
  }
  for (size_t i = 0; i < stats_.block_issues.size(); ++i)
  {
    stats_.block_issues[i] += scratch.block_issues[i];
  }
  out = std::move(packet);
  return NavdataStatus::kOk;
}

std::vector<uint8_t> encodeNavdata(const NavdataPacket& p, const std::vector<RawNavdataBlock>& extra)
{
  std::vector<uint8_t> out(kNavdataHeaderBytes);
  out.reserve(2200);
  storeU32(out.data(), p.magic);
  storeU32(out.data() + 4, p.state);
  storeU32(out.data() + 8, p.sequence);
  storeU32(out.data() + 12, p.vision_defined);
  encodeBlock(p.demo, out);
  encodeBlock(p.time, out);
  encodeBlock(p.raw_measures, out);
  encodeBlock(p.phys_measures, out);
  encodeBlock(p.euler_angles, out);
  encodeBlock(p.references, out);
  encodeBlock(p.trims, out);
  encodeBlock(p.pwm, out);
  encodeBlock(p.altitude, out);
  encodeBlock(p.vision, out);
  encodeBlock(p.vision_detect, out);
  encodeBlock(p.watchdog, out);
  encodeBlock(p.pressure_raw, out);
  encodeBlock(p.magneto, out);
  encodeBlock(p.wind_speed, out);
  encodeBlock(p.kalman_pressure, out);
  encodeBlock(p.hdvideo_stream, out);
  encodeBlock(p.wifi, out);
  for (const RawNavdataBlock& b : extra)
  {
    const size_t at = out.size();
    out.resize(at + 4);
    storeU16(out.data() + at, b.tag);
    storeU16(out.data() + at + 2, static_cast<uint16_t>(b.body.size() + 4));
    out.insert(out.end(), b.body.begin(), b.body.end());
  }
  const uint32_t cks = navdataChecksum(out.data(), out.size());
  const size_t at = out.size();
  out.resize(at + kNavdataChecksumBlockBytes);
  storeU16(out.data() + at, kNavdataChecksumTag);
  storeU16(out.data() + at + 2, static_cast<uint16_t>(kNavdataChecksumBlockBytes));
  storeU32(out.data() + at + 4, cks);
  return out;
}

size_t navdataBlockFieldBytes(uint16_t tag)
{
  switch (tag)
  {
    case kTagDemo:
      return 4 + fieldBytes<NavdataDemo>();
    case kTagTime:
      return 4 + fieldBytes<NavdataTime>();
    case kTagRawMeasures:
      return 4 + fieldBytes<NavdataRawMeasures>();
    case kTagPhysMeasures:
      return 4 + fieldBytes<NavdataPhysMeasures>();
    case kTagEulerAngles:
      return 4 + fieldBytes<NavdataEulerAngles>();
    case kTagReferences:
      return 4 + fieldBytes<NavdataReferences>();
    case kTagTrims:
      return 4 + fieldBytes<NavdataTrims>();
    case kTagPwm:
      return 4 + fieldBytes<NavdataPwm>();
    case kTagAltitude:
      return 4 + fieldBytes<NavdataAltitude>();
    case kTagVision:
      return 4 + fieldBytes<NavdataVision>();
    case kTagVisionDetect:
      return 4 + fieldBytes<NavdataVisionDetect>();
    case kTagWatchdog:
      return 4 + fieldBytes<NavdataWatchdog>();
    case kTagPressureRaw:
      return 4 + fieldBytes<NavdataPressureRaw>();
    case kTagMagneto:
      return 4 + fieldBytes<NavdataMagneto>();
    case kTagWindSpeed:
      return 4 + fieldBytes<NavdataWindSpeed>();
    case kTagKalmanPressure:
      return 4 + fieldBytes<NavdataKalmanPressure>();
    case kTagHdVideoStream:
      return 4 + fieldBytes<NavdataHdVideoStream>();
    case kTagWifi:
      return 4 + fieldBytes<NavdataWifi>();
    default:
      return 0;
  }
}

}  // namespace ardrone_protocol
