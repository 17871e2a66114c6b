#ifndef ARDRONE_PROTOCOL_UVLC_CODEC_H
#define ARDRONE_PROTOCOL_UVLC_CODEC_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ardrone_protocol
{
// AR.Drone 1.0 video, codec 0x20 "UVLC" (VLIB): a simplified H.263-like intra codec. The format
// facts, with their public sources, are in docs/VIDEO_ARDRONE1.md. In short: the stream is a
// sequence of 32-bit little-endian words read most significant bit first; a picture is a picture
// start code + header, then one GOB per 16-row blockline (GOB 0 shares the picture start code, the
// others have their own start code and a 5-bit quantizer), each GOB width/16 macroblocks of four
// Y and two chroma 8x8 blocks (4:2:0), then a picture end code.

// Picture formats of the picture header (2 bits). Sizes are base << (resolution - 1), with base
// 88x72 for CIF and 160x120 for VGA: CIF 2 = 176x144 (the 1.0 bottom camera), VGA 2 = 320x240.
constexpr uint8_t kUvlcFormatCif = 1;
constexpr uint8_t kUvlcFormatVga = 2;
constexpr uint8_t kUvlcPictureIntra = 0;
constexpr uint8_t kUvlcPictureInter = 1;
// 22-bit start codes: 0x20 | gob for UVLC (GOB 0 = picture start), 0x3F = picture end; P264
// (codec 0x40) uses 0x40 | gob.
constexpr uint32_t kUvlcStartCodePrefix = 0x20;
constexpr uint32_t kUvlcPictureEndGob = 0x1F;
constexpr uint32_t kP264StartCodePrefix = 0x40;
// A GOB number is 5 bits and 31 is the end code: at most 31 blocklines (496 rows).
constexpr int kUvlcMaxGobs = 31;

struct UvlcPictureHeader
{
  uint8_t format = 0;        // kUvlcFormatCif or kUvlcFormatVga
  uint8_t resolution = 0;    // 1..5
  uint8_t picture_type = 0;  // 0 intra, 1 inter (decoded the same way, as the SDK does)
  uint8_t quant = 0;         // 1..31 (31 is the SDK's legacy table mode, equal to 2)
  uint32_t frame_number = 0;
  uint16_t width = 0;   // from format and resolution
  uint16_t height = 0;  // only whole macroblocks are coded: (width/16)*16 x (height/16)*16
};

// Picture size for a header's format and resolution; false if the pair is forbidden.
bool uvlcPictureSize(uint8_t format, uint8_t resolution, uint16_t& width, uint16_t& height);
// The (format, resolution) pair for a size; false if the header cannot describe it.
bool uvlcFormatForSize(int width, int height, uint8_t& format, uint8_t& resolution);

// A planar YCbCr 4:2:0 picture, full-range (JFIF) samples, rows packed: y is width*height, cb and cr
// (width/2)*(height/2). Uncoded margins (sizes that are not a multiple of 16) are black.
struct YuvPicture
{
  UvlcPictureHeader header;
  std::vector<uint8_t> y;
  std::vector<uint8_t> cb;
  std::vector<uint8_t> cr;
};

// Why a buffer or a picture was dropped.
enum class UvlcError : int
{
  kTruncated = 0,     // the data ended inside a picture (or a new picture began before it was complete)
  kBadStartCode,      // 22 bits at a GOB boundary are not a UVLC start code
  kGobOutOfOrder,     // a GOB number that is not the next one expected, or past the last blockline
  kRunPast64,         // a coefficient run that goes past the 64 coefficients of a block
  kBadCode,           // a level code longer than any coefficient can need
  kBadHeader,         // forbidden format or resolution, a size the GOB numbers cannot cover, quantizer 0,
                      // a picture type other than intra/inter, or a quantizer change out of 1..31
  kP264Unsupported,   // P264 (codec 0x40, PaVE codec 2): recognised and refused, not decoded
  kUnsupportedCodec,  // PaVE-wrapped data of another codec (H.264, MPEG-4)
  kCount
};
const char* toString(UvlcError error);

// Outcome of one decode() call.
enum class UvlcStatus : int
{
  kPicture = 0,  // `out` holds a complete picture
  kIncomplete,   // the buffer ended on a GOB boundary inside a picture: more GOBs may follow
  kDropped,      // an error, counted by reason (lastError()); the next picture decodes normally
};

// UVLC decoder for the AR.Drone 1.0 UDP video stream. Accepts one datagram at a time, raw (what
// the SDK hands to VLIB) or PaVE-wrapped (codec 1 = VLIB; codec 2 = P264 is refused). A picture may
// also be split over several datagrams at GOB boundaries, as the SDK's decoder allows. Not
// thread-safe: one instance per stream.
class UvlcDecoder
{
public:
  UvlcStatus decode(const uint8_t* data, size_t size, YuvPicture& out);
  // Forget a partly decoded picture (reconnect).
  void reset();

  uint64_t errorCount(UvlcError e) const
  {
    return errors_[static_cast<size_t>(e)];
  }
  uint64_t totalErrors() const;
  uint64_t picturesDecoded() const
  {
    return pictures_;
  }
  // The reason and a human-readable detail of the last kDropped.
  UvlcError lastError() const
  {
    return last_error_;
  }
  const std::string& lastErrorDetail() const
  {
    return last_detail_;
  }

private:
  class BitReader;
  UvlcStatus drop(UvlcError e, std::string detail);
  bool startPicture(BitReader& bits);
  bool decodeGob(BitReader& bits, int gob, int quant);

  std::vector<uint8_t> swapped_;  // the buffer with each 32-bit word byte-reversed, zero-padded
  YuvPicture picture_;            // the picture being decoded
  bool in_picture_ = false;
  int next_gob_ = 0;
  int num_gobs_ = 0;
  int mbs_per_gob_ = 0;
  std::array<uint64_t, static_cast<size_t>(UvlcError::kCount)> errors_{};
  uint64_t pictures_ = 0;
  UvlcError last_error_ = UvlcError::kCount;
  std::string last_detail_;
};

// UVLC encoder, as the drone's firmware produces (intra pictures, one quantizer for the whole
// picture, every macroblock coded): forward DCT, quantisation by the SDK's table, zig-zag, UVLC
// run/level codes. For the emulator and the tests.
class UvlcEncoder
{
public:
  struct Params
  {
    // 1 (finest) .. 31; 31 is the legacy table mode (steps of quantizer 2) that the 1.0 firmware
    // uses when its bitrate control is off; with it on, the firmware moves between 2 and 30.
    int quant = 31;
    void validate() const;
  };

  UvlcEncoder();
  explicit UvlcEncoder(const Params& params);

  // Encodes rgb8 (rows `step` bytes apart) of a size uvlcFormatForSize() accepts. Returns the
  // datagram payload (a whole number of 32-bit words). Throws std::invalid_argument on a bad size.
  std::vector<uint8_t> encodeRgb(const uint8_t* rgb, int width, int height, size_t step, uint32_t frame_number);
  // Encodes a planar picture (header.width/height must be set, planes sized as YuvPicture says).
  std::vector<uint8_t> encode(const YuvPicture& picture, uint32_t frame_number);

  const Params& params() const
  {
    return params_;
  }

private:
  Params params_;
  YuvPicture scratch_;
};

// Full-range (JFIF) conversions between rgb8 and planar 4:2:0. rgbFromYuv writes the rectangle
// (x0, y0, w, h) of the picture as packed rgb8 (3 * w bytes per row); false if the rectangle is not
// inside the picture.
void yuvFromRgb(const uint8_t* rgb, int width, int height, size_t step, YuvPicture& out);
bool rgbFromYuv(const YuvPicture& picture, int x0, int y0, int w, int h, std::vector<uint8_t>& rgb);

// Peak signal-to-noise ratio (dB) between two equal-sized 8-bit buffers; +inf when identical.
double psnr8(const uint8_t* a, const uint8_t* b, size_t n);

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_UVLC_CODEC_H
