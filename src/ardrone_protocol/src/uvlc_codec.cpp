#include "ardrone_protocol/uvlc_codec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

#include "ardrone_protocol/pave.h"

namespace ardrone_protocol
{
namespace
{
// Zig-zag scan: position k of the coded coefficient list -> row-major index in the 8x8 block
// (the H.263 / JPEG order, which the SDK's table video_zztable_t81 also uses).
constexpr std::array<uint8_t, 64> kZigZag = {
    0,  1,  8,  16, 9,  2,  3,  10, 17, 24, 32, 25, 18, 11, 4,  5,  12, 19, 26, 33, 40, 48,
    41, 34, 27, 20, 13, 6,  7,  14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36, 29, 22, 15, 23,
    30, 37, 44, 51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60, 61, 54, 47, 55, 62, 63,
};

// Longest level prefix accepted: magnitudes up to 2^12 - 1, far above what an 8x8 DCT of 8-bit
// samples divided by the smallest AC step (3) can reach.
constexpr int kMaxLevelZeros = 12;

// Dequantisation step of row-major coefficient i at quantizer q (the SDK's QUANT_I):
// 1 + (1 + row + column) * q, where q = 31 is the legacy "table" mode and means 2.
struct QuantTables
{
  std::array<std::array<float, 64>, 32> step{};
  QuantTables()
  {
    for (int q = 0; q < 32; ++q)
    {
      const int qq = q == 31 ? 2 : q;
      for (int i = 0; i < 64; ++i)
      {
        step[q][i] = static_cast<float>(1 + (1 + i / 8 + i % 8) * qq);
      }
    }
  }
};
const QuantTables& quantTables()
{
  static const QuantTables tables;
  return tables;
}

// Orthonormal 8-point DCT basis: kBasis[u][x] = c(u)/2 cos((2x + 1) u pi / 16), c(0) = 1/sqrt(2).
struct DctBasis
{
  float m[8][8];
  DctBasis()
  {
    for (int u = 0; u < 8; ++u)
    {
      const double c = u == 0 ? std::sqrt(0.5) : 1.0;
      for (int x = 0; x < 8; ++x)
      {
        m[u][x] = static_cast<float>(0.5 * c * std::cos((2 * x + 1) * u * M_PI / 16.0));
      }
    }
  }
};
const DctBasis& basis()
{
  static const DctBasis b;
  return b;
}

inline uint8_t clamp8(float v)
{
  const int i = static_cast<int>(std::lrint(v));
  return static_cast<uint8_t>(std::min(255, std::max(0, i)));
}

// Inverse 2-D DCT of coef (row-major; only rows in row_mask and columns below col_end non-zero)
// into an 8x8 block of dst.
void inverseDct(const float* coef, unsigned row_mask, int col_end, uint8_t* dst, size_t stride)
{
  const DctBasis& b = basis();
  float tmp[8][8];
  int rows[8];
  int n = 0;
  for (int v = 0; v < 8; ++v)
  {
    if ((row_mask >> v) & 1u)
    {
      const float* f = coef + 8 * v;
      float* t = tmp[n];
      for (int x = 0; x < 8; ++x)
      {
        t[x] = f[0] * b.m[0][x];
      }
      for (int u = 1; u < col_end; ++u)
      {
        for (int x = 0; x < 8; ++x)
        {
          t[x] += f[u] * b.m[u][x];
        }
      }
      rows[n++] = v;
    }
  }
  for (int y = 0; y < 8; ++y)
  {
    float out[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int k = 0; k < n; ++k)
    {
      const float m = b.m[rows[k]][y];
      for (int x = 0; x < 8; ++x)
      {
        out[x] += m * tmp[k][x];
      }
    }
    uint8_t* d = dst + y * stride;
    for (int x = 0; x < 8; ++x)
    {
      d[x] = clamp8(out[x]);
    }
  }
}

void fillBlock(uint8_t value, uint8_t* dst, size_t stride)
{
  for (int y = 0; y < 8; ++y)
  {
    std::memset(dst + y * stride, value, 8);
  }
}

// Forward 2-D DCT (orthonormal) of an 8x8 block of samples.
void forwardDct(const uint8_t* src, size_t stride, float* coef)
{
  const DctBasis& b = basis();
  float tmp[8][8];  // tmp[y][u]: rows transformed
  for (int y = 0; y < 8; ++y)
  {
    const uint8_t* s = src + y * stride;
    for (int u = 0; u < 8; ++u)
    {
      float acc = 0.0f;
      for (int x = 0; x < 8; ++x)
      {
        acc += b.m[u][x] * s[x];
      }
      tmp[y][u] = acc;
    }
  }
  for (int v = 0; v < 8; ++v)
  {
    for (int u = 0; u < 8; ++u)
    {
      float acc = 0.0f;
      for (int y = 0; y < 8; ++y)
      {
        acc += b.m[v][y] * tmp[y][u];
      }
      coef[8 * v + u] = acc;
    }
  }
}

// MSB-first bit writer; finish() pads to a 32-bit word and stores each word little-endian, as the
// SDK's video_write_data() does on the drone.
class BitWriter
{
public:
  void put(uint32_t value, int n)
  {
    acc_ = (acc_ << n) | (value & (n == 32 ? 0xFFFFFFFFu : ((1u << n) - 1u)));
    fill_ += n;
    while (fill_ >= 8)
    {
      fill_ -= 8;
      bytes_.push_back(static_cast<uint8_t>(acc_ >> fill_));
    }
  }
  void align8()
  {
    if (fill_ > 0)
    {
      put(0, 8 - fill_);
    }
  }
  std::vector<uint8_t> finish()
  {
    align8();
    while (bytes_.size() % 4 != 0)
    {
      bytes_.push_back(0);
    }
    for (size_t i = 0; i < bytes_.size(); i += 4)
    {
      std::swap(bytes_[i], bytes_[i + 3]);
      std::swap(bytes_[i + 1], bytes_[i + 2]);
    }
    return std::move(bytes_);
  }

private:
  uint64_t acc_ = 0;
  int fill_ = 0;
  std::vector<uint8_t> bytes_;
};

int bitLength(uint32_t v)
{
  return v == 0 ? 0 : 32 - __builtin_clz(v);
}

// UVLC run code: "1" = 0, "01" = 1, then z zeros, a one and z - 1 bits for 2^(z-1) .. 2^z - 1.
void putRun(BitWriter& w, int run)
{
  if (run == 0)
  {
    w.put(1, 1);
    return;
  }
  const int z = bitLength(static_cast<uint32_t>(run));
  w.put(1, z + 1);
  if (z > 1)
  {
    w.put(static_cast<uint32_t>(run) - (1u << (z - 1)), z - 1);
  }
}

// UVLC level code: "1s" = +-1, "01" = end of block, then z zeros, a one, z - 1 bits of
// |level| - 2^(z-1), and the sign (1 = negative).
void putLevel(BitWriter& w, int level)
{
  const uint32_t sign = level < 0 ? 1u : 0u;
  const uint32_t mag = static_cast<uint32_t>(level < 0 ? -level : level);
  const int z = bitLength(mag);
  if (z == 1)
  {
    w.put(2u | sign, 2);
    return;
  }
  w.put(1, z + 1);
  w.put(((mag - (1u << (z - 1))) << 1) | sign, z);
}
}  // namespace

const char* toString(UvlcError error)
{
  switch (error)
  {
    case UvlcError::kTruncated:
      return "truncated picture";
    case UvlcError::kBadStartCode:
      return "bad start code";
    case UvlcError::kGobOutOfOrder:
      return "GOB out of order";
    case UvlcError::kRunPast64:
      return "coefficient run past 64";
    case UvlcError::kBadCode:
      return "invalid level code";
    case UvlcError::kBadHeader:
      return "bad picture header or quantizer";
    case UvlcError::kP264Unsupported:
      return "P264 (codec 0x40) not supported";
    case UvlcError::kUnsupportedCodec:
      return "PaVE codec is not UVLC";
    case UvlcError::kCount:
      break;
  }
  return "unknown";
}

bool uvlcPictureSize(uint8_t format, uint8_t resolution, uint16_t& width, uint16_t& height)
{
  if (resolution < 1 || resolution > 5)
  {
    return false;
  }
  int w = 0;
  int h = 0;
  if (format == kUvlcFormatCif)
  {
    w = 88;
    h = 72;
  }
  else if (format == kUvlcFormatVga)
  {
    w = 160;
    h = 120;
  }
  else
  {
    return false;
  }
  width = static_cast<uint16_t>(w << (resolution - 1));
  height = static_cast<uint16_t>(h << (resolution - 1));
  return true;
}

bool uvlcFormatForSize(int width, int height, uint8_t& format, uint8_t& resolution)
{
  for (uint8_t f : {kUvlcFormatCif, kUvlcFormatVga})
  {
    for (uint8_t r = 1; r <= 5; ++r)
    {
      uint16_t w = 0;
      uint16_t h = 0;
      uvlcPictureSize(f, r, w, h);
      if (w == width && h == height)
      {
        format = f;
        resolution = r;
        return true;
      }
    }
  }
  return false;
}

// MSB-first reader over the word-swapped buffer (so the logical bit stream is big-endian bytes).
// The buffer carries at least 8 zero bytes past `bits` so that peeks never read out of bounds.
class UvlcDecoder::BitReader
{
public:
  BitReader(const uint8_t* data, size_t bits) : data_(data), bits_(bits) {}
  uint32_t peek32() const
  {
    uint64_t w;
    std::memcpy(&w, data_ + (pos_ >> 3), 8);
    w = __builtin_bswap64(w);
    return static_cast<uint32_t>((w << (pos_ & 7)) >> 32);
  }
  uint32_t read(int n)
  {
    const uint32_t v = peek32() >> (32 - n);
    pos_ += n;
    return v;
  }
  void skip(int n)
  {
    pos_ += n;
  }
  void align8()
  {
    pos_ = (pos_ + 7) & ~static_cast<size_t>(7);
  }
  bool overrun() const
  {
    return pos_ > bits_;
  }
  size_t remaining() const
  {
    return pos_ >= bits_ ? 0 : bits_ - pos_;
  }
  size_t position() const
  {
    return pos_;
  }
  // True when every bit from here (byte-aligned) to the end is zero: only word padding is left.
  bool restIsZero() const
  {
    for (size_t i = pos_ >> 3; i < (bits_ >> 3); ++i)
    {
      if (data_[i] != 0)
      {
        return false;
      }
    }
    return true;
  }

private:
  const uint8_t* data_;
  size_t bits_;
  size_t pos_ = 0;
};

uint64_t UvlcDecoder::totalErrors() const
{
  uint64_t n = 0;
  for (uint64_t e : errors_)
  {
    n += e;
  }
  return n;
}

void UvlcDecoder::reset()
{
  in_picture_ = false;
  next_gob_ = 0;
}

UvlcStatus UvlcDecoder::drop(UvlcError e, std::string detail)
{
  ++errors_[static_cast<size_t>(e)];
  last_error_ = e;
  last_detail_ = std::move(detail);
  in_picture_ = false;
  next_gob_ = 0;
  return UvlcStatus::kDropped;
}

UvlcStatus UvlcDecoder::decode(const uint8_t* data, size_t size, YuvPicture& out)
{
  if (size >= 4 && std::memcmp(data, "PaVE", 4) == 0)
  {
    ardrone_protocol::PaveHeader h;
    if (size < ardrone_protocol::kPaveMinHeaderBytes || !ardrone_protocol::parsePaveHeader(data, size, h))
    {
      return drop(UvlcError::kTruncated, "PaVE header cut short (" + std::to_string(size) + " bytes)");
    }
    if (h.video_codec == ardrone_protocol::kPaveCodecP264)
    {
      return drop(UvlcError::kP264Unsupported, "PaVE frame " + std::to_string(h.frame_number) + " is P264");
    }
    if (h.video_codec != ardrone_protocol::kPaveCodecVlib)
    {
      return drop(UvlcError::kUnsupportedCodec, "PaVE codec " + std::to_string(h.video_codec));
    }
    if (h.header_size < ardrone_protocol::kPaveMinHeaderBytes || h.header_size > size ||
        h.payload_size > size - h.header_size)
    {
      return drop(UvlcError::kTruncated, "PaVE frame " + std::to_string(h.frame_number) + " announces " +
                                             std::to_string(h.payload_size) + " payload bytes, " +
                                             std::to_string(size) + " bytes received");
    }
    data += h.header_size;
    size = h.payload_size;
  }

  // Word-swap into a zero-padded copy: logical bit k of the stream is then bit 7 - k % 8 of byte k / 8.
  const size_t words = (size + 3) / 4;
  swapped_.assign(words * 4 + 32, 0);
  for (size_t i = 0; i < size; ++i)
  {
    swapped_[(i & ~static_cast<size_t>(3)) + 3 - (i & 3)] = data[i];
  }
  BitReader bits(swapped_.data(), words * 32);

  while (true)
  {
    bits.align8();
    // Zero bytes before a start code (word padding between datagram pieces) are skipped: a start
    // code itself never begins with three zero bytes.
    while (bits.remaining() >= 32 && (bits.peek32() >> 8) == 0)
    {
      bits.skip(8);
    }
    if (bits.remaining() < 22 || bits.restIsZero())
    {
      // End of the buffer (only zero padding left).
      if (in_picture_ && next_gob_ == num_gobs_)
      {
        break;  // complete; the end code is missing, which is tolerated
      }
      if (in_picture_)
      {
        return UvlcStatus::kIncomplete;
      }
      return drop(UvlcError::kTruncated, "no start code in the buffer");
    }
    const uint32_t code = bits.read(22);
    if ((code & ~0x1Fu) == kP264StartCodePrefix)
    {
      return drop(UvlcError::kP264Unsupported, "P264 start code (GOB " + std::to_string(code & 0x1F) + ")");
    }
    if ((code & ~0x1Fu) != kUvlcStartCodePrefix)
    {
      char hex[16];
      std::snprintf(hex, sizeof(hex), "0x%06X", code);
      return drop(UvlcError::kBadStartCode,
                  std::string("22 bits ") + hex + " at bit " + std::to_string(bits.position() - 22));
    }
    const int gob = static_cast<int>(code & 0x1F);
    if (gob == 0)
    {
      if (in_picture_)
      {
        ++errors_[static_cast<size_t>(UvlcError::kTruncated)];  // the previous picture never completed
        last_error_ = UvlcError::kTruncated;
        last_detail_ = "picture " + std::to_string(picture_.header.frame_number) + " ended after " +
                       std::to_string(next_gob_) + " of " + std::to_string(num_gobs_) + " GOBs";
      }
      if (!startPicture(bits))
      {
        return drop(last_error_, last_detail_);
      }
      if (!decodeGob(bits, 0, picture_.header.quant))
      {
        return drop(last_error_, last_detail_);
      }
    }
    else if (gob == static_cast<int>(kUvlcPictureEndGob))
    {
      if (!in_picture_)
      {
        return drop(UvlcError::kGobOutOfOrder, "picture end without a picture");
      }
      if (next_gob_ != num_gobs_)
      {
        return drop(UvlcError::kTruncated,
                    "picture end after " + std::to_string(next_gob_) + " of " + std::to_string(num_gobs_) + " GOBs");
      }
      break;
    }
    else
    {
      if (!in_picture_ || gob != next_gob_)
      {
        return drop(UvlcError::kGobOutOfOrder,
                    "GOB " + std::to_string(gob) + " where " +
                        (in_picture_ ? "GOB " + std::to_string(next_gob_) : std::string("a picture start")) +
                        " was expected");
      }
      const int quant = static_cast<int>(bits.read(5));
      if (bits.overrun())
      {
        return drop(UvlcError::kTruncated, "GOB header cut short");
      }
      if (quant == 0)
      {
        return drop(UvlcError::kBadHeader, "GOB " + std::to_string(gob) + " quantizer 0");
      }
      if (!decodeGob(bits, gob, quant))
      {
        return drop(last_error_, last_detail_);
      }
    }
  }
  in_picture_ = false;
  next_gob_ = 0;
  ++pictures_;
  std::swap(out, picture_);
  return UvlcStatus::kPicture;
}

bool UvlcDecoder::startPicture(BitReader& bits)
{
  in_picture_ = false;
  UvlcPictureHeader h;
  h.format = static_cast<uint8_t>(bits.read(2));
  h.resolution = static_cast<uint8_t>(bits.read(3));
  h.picture_type = static_cast<uint8_t>(bits.read(3));
  h.quant = static_cast<uint8_t>(bits.read(5));
  h.frame_number = bits.read(32);
  if (bits.overrun())
  {
    last_error_ = UvlcError::kTruncated;
    last_detail_ = "picture header cut short";
    return false;
  }
  last_error_ = UvlcError::kBadHeader;
  if (!uvlcPictureSize(h.format, h.resolution, h.width, h.height))
  {
    last_detail_ = "format " + std::to_string(h.format) + " resolution " + std::to_string(h.resolution);
    return false;
  }
  const int gobs = h.height / 16;
  const int mbs = h.width / 16;
  if (gobs < 1 || gobs > kUvlcMaxGobs || mbs < 1)
  {
    last_detail_ = std::to_string(h.width) + "x" + std::to_string(h.height) + " needs " + std::to_string(gobs) +
                   " GOBs; GOB numbers cover " + std::to_string(kUvlcMaxGobs);
    return false;
  }
  if (h.picture_type != kUvlcPictureIntra && h.picture_type != kUvlcPictureInter)
  {
    last_detail_ = "picture type " + std::to_string(h.picture_type);
    return false;
  }
  if (h.quant == 0)
  {
    last_detail_ = "picture quantizer 0";
    return false;
  }
  last_error_ = UvlcError::kCount;
  picture_.header = h;
  picture_.y.assign(static_cast<size_t>(h.width) * h.height, 0);
  picture_.cb.assign(static_cast<size_t>(h.width / 2) * (h.height / 2), 128);
  picture_.cr.assign(static_cast<size_t>(h.width / 2) * (h.height / 2), 128);
  num_gobs_ = gobs;
  mbs_per_gob_ = mbs;
  next_gob_ = 0;
  in_picture_ = true;
  return true;
}

bool UvlcDecoder::decodeGob(BitReader& bits, int gob, int quant)
{
  const QuantTables& qt = quantTables();
  const size_t ystride = picture_.header.width;
  const size_t cstride = picture_.header.width / 2;
  alignas(32) float coef[64];
  for (int mb = 0; mb < mbs_per_gob_; ++mb)
  {
    uint8_t* planes[6];
    size_t strides[6];
    uint8_t* y0 = picture_.y.data() + static_cast<size_t>(gob) * 16 * ystride + mb * 16;
    planes[0] = y0;
    planes[1] = y0 + 8;
    planes[2] = y0 + 8 * ystride;
    planes[3] = y0 + 8 * ystride + 8;
    planes[4] = picture_.cb.data() + static_cast<size_t>(gob) * 8 * cstride + mb * 8;
    planes[5] = picture_.cr.data() + static_cast<size_t>(gob) * 8 * cstride + mb * 8;
    strides[0] = strides[1] = strides[2] = strides[3] = ystride;
    strides[4] = strides[5] = cstride;

    const bool not_coded = bits.read(1) != 0;
    if (not_coded)
    {
      // All coefficients zero: the SDK's decoder writes samples 0 (Y, Cb and Cr alike).
      for (int b = 0; b < 6; ++b)
      {
        fillBlock(0, planes[b], strides[b]);
      }
      continue;
    }
    const uint32_t desc = bits.read(8);
    if ((desc >> 6) & 1u)
    {
      // DQUANT as the SDK's decoder reads it: 0 -> -1, 1 -> -2, 2 -> +2, 3 -> +3; it lasts until the
      // next GOB header.
      const uint32_t d = bits.read(2);
      const int dq = d < 2 ? -static_cast<int>(d) - 1 : static_cast<int>(d);
      quant += dq;
      if (quant < 1 || quant > 31)
      {
        last_error_ = UvlcError::kBadHeader;
        last_detail_ = "quantizer change to " + std::to_string(quant) + " in GOB " + std::to_string(gob);
        return false;
      }
    }
    const std::array<float, 64>& step = qt.step[quant];
    for (int b = 0; b < 6; ++b)
    {
      const uint32_t dc = bits.read(10);
      if (((desc >> b) & 1u) == 0)
      {
        fillBlock(clamp8(dc * step[0] / 8.0f), planes[b], strides[b]);
        continue;
      }
      std::memset(coef, 0, sizeof(coef));
      coef[0] = dc * step[0];
      unsigned row_mask = 1u;
      int col_end = 1;
      int pos = 0;
      while (true)
      {
        if (bits.overrun())
        {
          last_error_ = UvlcError::kTruncated;
          last_detail_ = "data ended in GOB " + std::to_string(gob) + " macroblock " + std::to_string(mb);
          return false;
        }
        uint32_t w = bits.peek32();
        int z = w == 0 ? 32 : __builtin_clz(w);
        if (z > 6)
        {
          // A run of 64 or more: no block has room for it.
          last_error_ = bits.remaining() < 32 ? UvlcError::kTruncated : UvlcError::kRunPast64;
          last_detail_ = "run code with " + std::to_string(z) + " leading zeros in GOB " + std::to_string(gob) +
                         " macroblock " + std::to_string(mb);
          return false;
        }
        int run = z;
        if (z > 1)
        {
          run = (1 << (z - 1)) + static_cast<int>((w << (z + 1)) >> (32 - (z - 1)));
          bits.skip(2 * z);
        }
        else
        {
          bits.skip(z + 1);
        }
        w = bits.peek32();
        z = w == 0 ? 32 : __builtin_clz(w);
        if (z == 1)
        {
          bits.skip(2);  // end of block
          break;
        }
        int level;
        if (z == 0)
        {
          level = ((w >> 30) & 1u) ? -1 : 1;
          bits.skip(2);
        }
        else
        {
          if (z > kMaxLevelZeros)
          {
            last_error_ = bits.remaining() < 32 ? UvlcError::kTruncated : UvlcError::kBadCode;
            last_detail_ = "level code with " + std::to_string(z) + " leading zeros in GOB " + std::to_string(gob) +
                           " macroblock " + std::to_string(mb);
            return false;
          }
          const uint32_t v = (w << (z + 1)) >> (32 - z);  // z - 1 magnitude bits, then the sign
          const int mag = (1 << (z - 1)) + static_cast<int>(v >> 1);
          level = (v & 1u) ? -mag : mag;
          bits.skip(2 * z + 1);
        }
        pos += run + 1;
        if (pos > 63)
        {
          last_error_ = UvlcError::kRunPast64;
          last_detail_ = "coefficient " + std::to_string(pos) + " in GOB " + std::to_string(gob) + " macroblock " +
                         std::to_string(mb);
          return false;
        }
        const int idx = kZigZag[pos];
        coef[idx] = level * step[idx];
        row_mask |= 1u << (idx >> 3);
        col_end = std::max(col_end, (idx & 7) + 1);
      }
      inverseDct(coef, row_mask, col_end, planes[b], strides[b]);
    }
    if (bits.overrun())
    {
      last_error_ = UvlcError::kTruncated;
      last_detail_ = "data ended in GOB " + std::to_string(gob) + " macroblock " + std::to_string(mb);
      return false;
    }
  }
  next_gob_ = gob + 1;
  return true;
}

void UvlcEncoder::Params::validate() const
{
  if (quant < 1 || quant > 31)
  {
    throw std::invalid_argument("UvlcEncoder: quant = " + std::to_string(quant) + " (must be in [1, 31])");
  }
}

UvlcEncoder::UvlcEncoder() : UvlcEncoder(Params{}) {}

UvlcEncoder::UvlcEncoder(const Params& params) : params_(params)
{
  params_.validate();
}

std::vector<uint8_t> UvlcEncoder::encodeRgb(const uint8_t* rgb, int width, int height, size_t step,
                                            uint32_t frame_number)
{
  uint8_t format = 0;
  uint8_t resolution = 0;
  if (!uvlcFormatForSize(width, height, format, resolution))
  {
    throw std::invalid_argument("UvlcEncoder: " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not a UVLC picture size (88x72 or 160x120 times 1, 2, 4, 8, 16)");
  }
  yuvFromRgb(rgb, width, height, step, scratch_);
  return encode(scratch_, frame_number);
}

std::vector<uint8_t> UvlcEncoder::encode(const YuvPicture& picture, uint32_t frame_number)
{
  const int width = picture.header.width;
  const int height = picture.header.height;
  uint8_t format = 0;
  uint8_t resolution = 0;
  if (!uvlcFormatForSize(width, height, format, resolution) || height / 16 > kUvlcMaxGobs)
  {
    throw std::invalid_argument("UvlcEncoder: cannot encode " + std::to_string(width) + "x" + std::to_string(height));
  }
  const size_t csize = static_cast<size_t>(width / 2) * (height / 2);
  if (picture.y.size() != static_cast<size_t>(width) * height || picture.cb.size() != csize ||
      picture.cr.size() != csize)
  {
    throw std::invalid_argument("UvlcEncoder: plane sizes do not match " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  const int quant = params_.quant;
  const std::array<float, 64>& step = quantTables().step[quant];
  const int gobs = height / 16;
  const int mbs = width / 16;
  const size_t ystride = width;
  const size_t cstride = width / 2;

  BitWriter w;
  alignas(32) float coef[64];
  int levels[6][64];
  for (int gob = 0; gob < gobs; ++gob)
  {
    w.align8();
    w.put(kUvlcStartCodePrefix | static_cast<uint32_t>(gob), 22);
    if (gob == 0)
    {
      w.put(format, 2);
      w.put(resolution, 3);
      w.put(kUvlcPictureIntra, 3);
      w.put(static_cast<uint32_t>(quant), 5);
      w.put(frame_number, 32);
    }
    else
    {
      w.put(static_cast<uint32_t>(quant), 5);
    }
    for (int mb = 0; mb < mbs; ++mb)
    {
      const uint8_t* y0 = picture.y.data() + static_cast<size_t>(gob) * 16 * ystride + mb * 16;
      const uint8_t* blocks[6] = {y0,
                                  y0 + 8,
                                  y0 + 8 * ystride,
                                  y0 + 8 * ystride + 8,
                                  picture.cb.data() + static_cast<size_t>(gob) * 8 * cstride + mb * 8,
                                  picture.cr.data() + static_cast<size_t>(gob) * 8 * cstride + mb * 8};
      uint32_t desc = 0x80;  // bit 7 is always 1 (no zero byte); no DQUANT
      for (int b = 0; b < 6; ++b)
      {
        forwardDct(blocks[b], b < 4 ? ystride : cstride, coef);
        // DC: never 0 (the SDK's encoder does the same, and its decoder misbehaves on DC 0).
        levels[b][0] = std::min(1023, std::max(1, static_cast<int>(std::lrint(coef[0] / step[0]))));
        bool ac = false;
        for (int i = 1; i < 64; ++i)
        {
          const int l = static_cast<int>(std::lrint(coef[i] / step[i]));
          levels[b][i] = std::min(2047, std::max(-2047, l));
          ac = ac || l != 0;
        }
        desc |= (ac ? 1u : 0u) << b;
      }
      w.put(0, 1);  // macroblock coded
      w.put(desc, 8);
      for (int b = 0; b < 6; ++b)
      {
        w.put(static_cast<uint32_t>(levels[b][0]), 10);
        if (((desc >> b) & 1u) == 0)
        {
          continue;
        }
        int run = 0;
        for (int k = 1; k < 64; ++k)
        {
          const int l = levels[b][kZigZag[k]];
          if (l == 0)
          {
            ++run;
            continue;
          }
          putRun(w, run);
          putLevel(w, l);
          run = 0;
        }
        w.put(0x5, 3);  // run 0 + end of block
      }
    }
  }
  w.align8();
  w.put(kUvlcStartCodePrefix | kUvlcPictureEndGob, 22);
  return w.finish();
}

void yuvFromRgb(const uint8_t* rgb, int width, int height, size_t step, YuvPicture& out)
{
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
  {
    throw std::invalid_argument("yuvFromRgb: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " must be positive and even");
  }
  uint8_t format = 0;
  uint8_t resolution = 0;
  out.header = UvlcPictureHeader{};
  if (uvlcFormatForSize(width, height, format, resolution))
  {
    out.header.format = format;
    out.header.resolution = resolution;
  }
  out.header.width = static_cast<uint16_t>(width);
  out.header.height = static_cast<uint16_t>(height);
  out.y.resize(static_cast<size_t>(width) * height);
  const int cw = width / 2;
  out.cb.resize(static_cast<size_t>(cw) * (height / 2));
  out.cr.resize(out.cb.size());
  // JFIF: Y = .299 R + .587 G + .114 B; Cb = 128 + (B - Y) / 1.772; Cr = 128 + (R - Y) / 1.402
  // (16.16 fixed point).
  for (int y = 0; y < height; ++y)
  {
    const uint8_t* p = rgb + y * step;
    uint8_t* dy = out.y.data() + static_cast<size_t>(y) * width;
    for (int x = 0; x < width; ++x, p += 3)
    {
      dy[x] = static_cast<uint8_t>((19595 * p[0] + 38470 * p[1] + 7471 * p[2] + 32768) >> 16);
    }
  }
  for (int y = 0; y < height / 2; ++y)
  {
    const uint8_t* p0 = rgb + (2 * y) * step;
    const uint8_t* p1 = p0 + step;
    for (int x = 0; x < cw; ++x)
    {
      const int r = p0[6 * x] + p0[6 * x + 3] + p1[6 * x] + p1[6 * x + 3];
      const int g = p0[6 * x + 1] + p0[6 * x + 4] + p1[6 * x + 1] + p1[6 * x + 4];
      const int b = p0[6 * x + 2] + p0[6 * x + 5] + p1[6 * x + 2] + p1[6 * x + 5];
      // Sums of four samples: divide by 4 in the final shift.
      const int cb = (-11059 * r - 21709 * g + 32768 * b + (128 << 18) + (1 << 17)) >> 18;
      const int cr = (32768 * r - 27439 * g - 5329 * b + (128 << 18) + (1 << 17)) >> 18;
      out.cb[static_cast<size_t>(y) * cw + x] = static_cast<uint8_t>(std::min(255, std::max(0, cb)));
      out.cr[static_cast<size_t>(y) * cw + x] = static_cast<uint8_t>(std::min(255, std::max(0, cr)));
    }
  }
}

bool rgbFromYuv(const YuvPicture& picture, int x0, int y0, int w, int h, std::vector<uint8_t>& rgb)
{
  const int width = picture.header.width;
  const int height = picture.header.height;
  const int cw = width / 2;
  if (x0 < 0 || y0 < 0 || w <= 0 || h <= 0 || x0 + w > width || y0 + h > height ||
      picture.y.size() != static_cast<size_t>(width) * height ||
      picture.cb.size() != static_cast<size_t>(cw) * (height / 2) || picture.cr.size() != picture.cb.size())
  {
    return false;
  }
  rgb.resize(static_cast<size_t>(w) * h * 3);
  // JFIF: R = Y + 1.402 (Cr - 128); G = Y - .344136 (Cb - 128) - .714136 (Cr - 128); B = Y + 1.772 (Cb - 128)
  // (16.16 fixed point, chroma terms shared by the two pixels of a chroma sample).
  auto sat = [](int v) { return static_cast<uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); };
  auto put = [&sat](uint8_t* d, int yy, int dr, int dg, int db)
  {
    d[0] = sat((yy + dr) >> 16);
    d[1] = sat((yy + dg) >> 16);
    d[2] = sat((yy + db) >> 16);
  };
  for (int y = 0; y < h; ++y)
  {
    const int sy = y0 + y;
    const uint8_t* py = picture.y.data() + static_cast<size_t>(sy) * width;
    const uint8_t* pcb = picture.cb.data() + static_cast<size_t>(sy / 2) * cw;
    const uint8_t* pcr = picture.cr.data() + static_cast<size_t>(sy / 2) * cw;
    uint8_t* d = rgb.data() + static_cast<size_t>(y) * w * 3;
    int sx = x0;
    const int end = x0 + w;
    auto one = [&](int x, uint8_t* out)
    {
      const int u = pcb[x >> 1] - 128;
      const int v = pcr[x >> 1] - 128;
      put(out, py[x] << 16, 91881 * v + 32768, -22554 * u - 46802 * v + 32768, 116130 * u + 32768);
    };
    if ((sx & 1) != 0)
    {
      one(sx++, d);
      d += 3;
    }
    // Pixel pairs sharing one chroma sample.
    for (; sx + 1 < end; sx += 2, d += 6)
    {
      const int u = pcb[sx >> 1] - 128;
      const int v = pcr[sx >> 1] - 128;
      const int dr = 91881 * v + 32768;
      const int dg = -22554 * u - 46802 * v + 32768;
      const int db = 116130 * u + 32768;
      put(d, py[sx] << 16, dr, dg, db);
      put(d + 3, py[sx + 1] << 16, dr, dg, db);
    }
    if (sx < end)
    {
      one(sx, d);
    }
  }
  return true;
}

double psnr8(const uint8_t* a, const uint8_t* b, size_t n)
{
  if (n == 0)
  {
    return std::numeric_limits<double>::infinity();
  }
  double se = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    const double d = static_cast<double>(a[i]) - b[i];
    se += d * d;
  }
  if (se == 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return 10.0 * std::log10(255.0 * 255.0 * static_cast<double>(n) / se);
}

}  // namespace ardrone_protocol
