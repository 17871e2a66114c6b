#ifndef ARDRONE_PROTOCOL_PAVE_H
#define ARDRONE_PROTOCOL_PAVE_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ardrone_protocol
{
// PaVE ("Parrot Video Encapsulation") framing of the AR.Drone 2.0 video stream over TCP
// (docs/PROTOCOL.md §5.1): a header of header_size bytes (64, sometimes 68), then payload_size
// bytes of codec data (H.264 Annex B for codec 4).
constexpr uint32_t kPaveSignature = 0x45566150u;  // "PaVE" read as little-endian int32
constexpr size_t kPaveMinHeaderBytes = 64;
constexpr size_t kPaveMaxHeaderBytes = 255;

enum PaveCodec : uint8_t
{
  kPaveCodecUnknown = 0,
  kPaveCodecVlib = 1,
  kPaveCodecP264 = 2,
  kPaveCodecMpeg4Visual = 3,
  kPaveCodecMpeg4Avc = 4,  // H.264
};

enum PaveFrameType : uint8_t
{
  kPaveFrameUnknown = 0,
  kPaveFrameIdr = 1,
  kPaveFrameI = 2,
  kPaveFrameP = 3,
  kPaveFrameHeaders = 4,
};

constexpr uint8_t kPaveControlAdvertisement = 1u << 0;
constexpr uint8_t kPaveControlLastFrame = 1u << 1;

// The 64-byte parrot_video_encapsulation_t (SDK 2.0.1); bytes past 64 of a longer header are kept
// verbatim in `extra` so an encoder can reproduce them.
struct PaveHeader
{
  uint8_t version = 2;
  uint8_t video_codec = kPaveCodecMpeg4Avc;
  uint16_t header_size = 64;
  uint32_t payload_size = 0;
  uint16_t encoded_width = 0;
  uint16_t encoded_height = 0;
  uint16_t display_width = 0;
  uint16_t display_height = 0;
  uint32_t frame_number = 0;
  uint32_t timestamp_ms = 0;  // drone clock, not synchronised with navdata time
  uint8_t total_chunks = 1;
  uint8_t chunk_index = 0;
  uint8_t frame_type = kPaveFrameUnknown;
  uint8_t control = 0;
  uint32_t stream_byte_position_lw = 0;
  uint32_t stream_byte_position_uw = 0;
  uint16_t stream_id = 0;
  uint8_t total_slices = 1;
  uint8_t slice_index = 0;
  uint8_t header1_size = 0;  // SPS bytes (0 = none)
  uint8_t header2_size = 0;  // PPS bytes
  std::array<uint8_t, 2> reserved2{};
  uint32_t advertised_size = 0;
  std::array<uint8_t, 12> reserved3{};  // not always zero: kept so that re-encoding is lossless
  std::vector<uint8_t> extra;           // header bytes 64..header_size
};

// One complete PaVE frame; arrival_s is the caller's clock when its last byte was fed.
struct PaveFrame
{
  PaveHeader header;
  std::vector<uint8_t> payload;
  double arrival_s = 0.0;
};

// Why the parser skipped bytes or refused a frame.
enum class PaveError : int
{
  kGarbageBytes = 0,  // bytes skipped while looking for a "PaVE" signature (counted in bytes)
  kBadHeaderSize,     // header_size below 64 or above 255
  kOversizedPayload,  // payload_size above the configured maximum
  kBadDimensions,     // zero or implausible width/height, or display larger than encoded
  kCount
};
const char* toString(PaveError error);

// Streaming PaVE parser for a TCP byte stream: feed() any chunk, then next() until it returns
// false. After garbage or a refused header it resynchronises on the next "PaVE" signature.
// Memory is bounded by max_payload_bytes plus one feed chunk.
class PaveParser
{
public:
  struct Params
  {
    size_t max_payload_bytes = 1u << 20;  // an H.264 720p IDR is below 200 kB
    uint16_t max_dimension_px = 4096;
    void validate() const;
  };

  PaveParser();
  explicit PaveParser(const Params& params);

  void feed(const uint8_t* data, size_t size, double arrival_s = 0.0);
  // Extracts the next complete frame, if any.
  bool next(PaveFrame& out);
  // Drops buffered bytes (on reconnect).
  void reset();

  uint64_t errorCount(PaveError e) const
  {
    return errors_[static_cast<size_t>(e)];
  }
  uint64_t framesParsed() const
  {
    return frames_;
  }
  size_t bufferedBytes() const
  {
    return buffer_.size() - read_;
  }

private:
  void count(PaveError e, uint64_t n = 1)
  {
    errors_[static_cast<size_t>(e)] += n;
  }
  void compact();

  Params params_;
  std::vector<uint8_t> buffer_;
  size_t read_ = 0;
  double last_arrival_s_ = 0.0;
  std::array<uint64_t, static_cast<size_t>(PaveError::kCount)> errors_{};
  uint64_t frames_ = 0;
};

// Parses a header at `data` (at least 64 bytes, signature included). Returns false if the
// signature is missing. Does not range-check the fields (PaveParser does).
bool parsePaveHeader(const uint8_t* data, size_t size, PaveHeader& out);

// Serialises header + payload, with header_size taken from the header (>= 64; bytes past 64 from
// header.extra, zero-padded) and payload_size set to payload's length. For emulators and tests.
std::vector<uint8_t> encodePaveFrame(const PaveHeader& header, const uint8_t* payload, size_t payload_size);

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_PAVE_H
