#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../capture_pictures.h"
#include "ardrone_driver/ardrone1_camera.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/pave.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_driver
{
namespace
{
using ardrone_protocol::composeArdrone1Picture;
using ardrone_protocol::kUvlcFormatCif;
using ardrone_protocol::kUvlcPictureInter;
using ardrone_protocol::kUvlcPictureIntra;
using ardrone_protocol::psnr8;
using ardrone_protocol::resizeRgbArea;
using ardrone_protocol::rgbFromYuv;
using ardrone_protocol::UvlcDecoder;
using ardrone_protocol::UvlcEncoder;
using ardrone_protocol::UvlcError;
using ardrone_protocol::uvlcFormatForSize;
using ardrone_protocol::UvlcStatus;
using ardrone_protocol::YuvPicture;
// ---------------------------------------------------------------------------------------------
// A bitstream written by hand from the format's tables (docs/VIDEO_ARDRONE1.md), independent of
// the encoder: bits are appended MSB first, and each 32-bit word is stored little-endian.
class HandStream
{
public:
  void bits(uint32_t value, int n)
  {
    for (int i = n - 1; i >= 0; --i)
    {
      bits_.push_back(((value >> i) & 1u) != 0);
    }
  }
  void bits(const std::string& s)
  {
    for (char c : s)
    {
      bits_.push_back(c == '1');
    }
  }
  void align()
  {
    while (bits_.size() % 8 != 0)
    {
      bits_.push_back(false);
    }
  }
  void startCode(int gob)
  {
    align();
    bits(0x20u | static_cast<uint32_t>(gob), 22);
  }
  // Run table: "1" 0, "01" 1, "001x" 2-3, "0001xx" 4-7, ... "0000001xxxxx" 32-63.
  void run(int r)
  {
    if (r == 0)
    {
      bits("1");
      return;
    }
    if (r == 1)
    {
      bits("01");
      return;
    }
    int z = 2;
    while (r >= (1 << z))
    {
      ++z;
    }
    bits(std::string(static_cast<size_t>(z), '0') + "1");
    bits(static_cast<uint32_t>(r - (1 << (z - 1))), z - 1);
  }
  // Level table: "1s" +-1, "01" end of block, "001xs" 2-3, "0001xxs" 4-7, ... "00000001xxxxxxs" 64-127.
  void level(int l)
  {
    const int m = std::abs(l);
    const uint32_t s = l < 0 ? 1u : 0u;
    if (m == 1)
    {
      bits("1");
      bits(s, 1);
      return;
    }
    int z = 2;
    while (m >= (1 << z))
    {
      ++z;
    }
    bits(std::string(static_cast<size_t>(z), '0') + "1");
    bits(static_cast<uint32_t>(m - (1 << (z - 1))), z - 1);
    bits(s, 1);
  }
  void endOfBlock()
  {
    bits("1");   // a run code (ignored) ...
    bits("01");  // ... then the EOB level code
  }
  std::vector<uint8_t> bytes() const
  {
    std::vector<bool> b = bits_;
    while (b.size() % 32 != 0)
    {
      b.push_back(false);
    }
    std::vector<uint8_t> out(b.size() / 8, 0);
    for (size_t w = 0; w < out.size() / 4; ++w)
    {
      uint32_t word = 0;
      for (int i = 0; i < 32; ++i)
      {
        word = (word << 1) | (b[w * 32 + i] ? 1u : 0u);
      }
      for (int k = 0; k < 4; ++k)
      {
        out[w * 4 + k] = static_cast<uint8_t>(word >> (8 * k));
      }
    }
    return out;
  }

private:
  std::vector<bool> bits_;
};

// One block as coded: DC level and (run, level) pairs in zig-zag order.
struct HandBlock
{
  int dc = 0;
  std::vector<std::pair<int, int>> ac;
};

struct HandMacroblock
{
  bool coded = true;
  int dquant_code = -1;  // 2-bit DQUANT code, -1 = none
  HandBlock blocks[6];
};

void putMacroblock(HandStream& s, const HandMacroblock& mb)
{
  if (!mb.coded)
  {
    s.bits("1");
    return;
  }
  s.bits("0");
  uint32_t desc = 0x80;
  for (int b = 0; b < 6; ++b)
  {
    desc |= (mb.blocks[b].ac.empty() ? 0u : 1u) << b;
  }
  desc |= (mb.dquant_code >= 0 ? 1u : 0u) << 6;
  s.bits(desc, 8);
  if (mb.dquant_code >= 0)
  {
    s.bits(static_cast<uint32_t>(mb.dquant_code), 2);
  }
  for (const HandBlock& b : mb.blocks)
  {
    s.bits(static_cast<uint32_t>(b.dc), 10);
    if (b.ac.empty())
    {
      continue;
    }
    for (const auto& ra : b.ac)
    {
      s.run(ra.first);
      s.level(ra.second);
    }
    s.endOfBlock();
  }
}

// The reference picture: 176x144 (CIF format, resolution 2: 11 x 9 macroblocks), picture
// quantizer 5. Every macroblock codes DC levels Y 100, Cb 160, Cr 200 unless changed below.
constexpr int kW = 176;
constexpr int kH = 144;
constexpr int kMbs = 11;
constexpr int kGobs = 9;
constexpr uint32_t kFrame = 1234567;

std::vector<std::vector<HandMacroblock>> referenceMacroblocks()
{
  HandMacroblock plain;
  for (int b = 0; b < 6; ++b)
  {
    plain.blocks[b].dc = b < 4 ? 100 : (b == 4 ? 160 : 200);
  }
  std::vector<std::vector<HandMacroblock>> g(kGobs, std::vector<HandMacroblock>(kMbs, plain));
  // GOB 0, MB 0, Y0: one AC coefficient, zig-zag position 1 (row 0, column 1), level 2.
  g[0][0].blocks[0].ac = {{0, 2}};
  // GOB 0, MB 0, Y1: zig-zag position 2 (row 1, column 0) level -3 (run 1), then position 9
  // (row 3, column 0) level 1 (run 6).
  g[0][0].blocks[1].ac = {{1, -3}, {6, 1}};
  // GOB 0, MB 1, Cr: the longest run (62) to the last coefficient (row 7, column 7), level -5.
  g[0][1].blocks[5].ac = {{62, -5}};
  // GOB 4, MB 0, Y0: a long level code (64..127 range): level 64 at position 1.
  g[4][0].blocks[0].ac = {{0, 64}};
  // GOB 1, MB 3: not coded.
  g[1][3].coded = false;
  // GOB 2, MB 10 (last of the GOB): DQUANT code 2 = +2 (quantizer 7 from here to the GOB's end).
  g[2][10].dquant_code = 2;
  return g;
}

// GOB quantizers: GOB 0 takes the picture's (5); GOB 3 switches to 9.
int gobQuant(int gob)
{
  return gob == 3 ? 9 : 5;
}

std::vector<uint8_t> buildPicture(int first_gob, int end_gob, bool with_header, bool with_end)
{
  const auto mbs = referenceMacroblocks();
  HandStream s;
  for (int gob = first_gob; gob < end_gob; ++gob)
  {
    s.startCode(gob);
    if (gob == 0)
    {
      EXPECT_TRUE(with_header);
      s.bits(1, 2);  // format CIF
      s.bits(2, 3);  // resolution 2: QCIF
      s.bits(0, 3);  // intra
      s.bits(5, 5);  // quantizer
      s.bits(kFrame, 32);
    }
    else
    {
      s.bits(static_cast<uint32_t>(gobQuant(gob)), 5);
    }
    for (const HandMacroblock& mb : mbs[gob])
    {
      putMacroblock(s, mb);
    }
  }
  if (with_end)
  {
    s.startCode(0x1F);
  }
  return s.bytes();
}

// Pixel values by hand: f(x, y) = sum over (v, u) of c(u) c(v) / 4 F(v, u) cos((2x+1)u pi/16)
// cos((2y+1)v pi/16), F = level * (1 + (1 + v + u) q), c(0) = 1/sqrt(2), c(k > 0) = 1.
double basisValue(int v, int u, int x, int y)
{
  const double cu = u == 0 ? std::sqrt(0.5) : 1.0;
  const double cv = v == 0 ? std::sqrt(0.5) : 1.0;
  return cu * cv / 4.0 * std::cos((2 * x + 1) * u * M_PI / 16.0) * std::cos((2 * y + 1) * v * M_PI / 16.0);
}

double step(int v, int u, int q)
{
  return 1.0 + (1 + v + u) * q;
}

YuvPicture decodeOne(const std::vector<uint8_t>& bytes, UvlcDecoder& d)
{
  YuvPicture p;
  EXPECT_EQ(d.decode(bytes.data(), bytes.size(), p), UvlcStatus::kPicture)
      << toString(d.lastError()) << ": " << d.lastErrorDetail();
  return p;
}

uint8_t at(const std::vector<uint8_t>& plane, int stride, int x, int y)
{
  return plane[static_cast<size_t>(y) * stride + x];
}

TEST(Uvlc, HandBuiltPictureHeaderIsExact)
{
  const std::vector<uint8_t> bytes = buildPicture(0, kGobs, true, true);
  // The first word is the picture start code as the SDK's dispatcher tests it: bits 31..10 of the
  // little-endian word, (word & 0xFFFE7C00) == 0 with bit 15 set for UVLC.
  const uint32_t w0 = bytes[0] | bytes[1] << 8 | bytes[2] << 16 | static_cast<uint32_t>(bytes[3]) << 24;
  EXPECT_EQ(w0 & 0xFFFE7C00u, 0u);
  EXPECT_EQ(w0 & 0x8000u, 0x8000u);
  EXPECT_EQ(bytes.size() % 4, 0u);

  UvlcDecoder d;
  const YuvPicture p = decodeOne(bytes, d);
  EXPECT_EQ(p.header.format, kUvlcFormatCif);
  EXPECT_EQ(p.header.resolution, 2);
  EXPECT_EQ(p.header.picture_type, kUvlcPictureIntra);
  EXPECT_EQ(p.header.quant, 5);
  EXPECT_EQ(p.header.frame_number, kFrame);
  EXPECT_EQ(p.header.width, kW);
  EXPECT_EQ(p.header.height, kH);
  ASSERT_EQ(p.y.size(), static_cast<size_t>(kW * kH));
  ASSERT_EQ(p.cb.size(), static_cast<size_t>(kW * kH / 4));
  EXPECT_EQ(d.picturesDecoded(), 1u);
  EXPECT_EQ(d.totalErrors(), 0u);
}

TEST(Uvlc, HandBuiltPictureDecodesToHandComputedPixels)
{
  UvlcDecoder d;
  const YuvPicture p = decodeOne(buildPicture(0, kGobs, true, true), d);
  ASSERT_EQ(p.y.size(), static_cast<size_t>(kW * kH));
  const int cw = kW / 2;

  // DC-only blocks: level * (1 + q) / 8. q = 5: Y 100 * 6 / 8 = 75, Cb 160 * 6 / 8 = 120, Cr 150.
  EXPECT_EQ(at(p.y, kW, 40, 20), 75);    // GOB 1, MB 2
  EXPECT_EQ(at(p.cb, cw, 20, 10), 120);  // GOB 1, MB 2
  EXPECT_EQ(at(p.cr, cw, 20, 10), 150);
  // GOB 3 (quantizer 9): 100 * 10 / 8 = 125, Cb 200, Cr 250.
  EXPECT_EQ(at(p.y, kW, 5, 3 * 16 + 7), 125);
  EXPECT_EQ(at(p.cb, cw, 80, 3 * 8 + 1), 200);
  EXPECT_EQ(at(p.cr, cw, 80, 3 * 8 + 1), 250);
  // GOB 2, MB 10 after DQUANT +2 (quantizer 7): 100 * 8 / 8 = 100; MB 9 keeps quantizer 5.
  EXPECT_EQ(at(p.y, kW, 10 * 16 + 3, 2 * 16 + 3), 100);
  EXPECT_EQ(at(p.cb, cw, 10 * 8 + 3, 2 * 8 + 3), 160 * 8 / 8);
  EXPECT_EQ(at(p.y, kW, 9 * 16 + 3, 2 * 16 + 3), 75);
  // GOB 1, MB 3 not coded: every sample 0.
  for (int k = 0; k < 16; ++k)
  {
    EXPECT_EQ(at(p.y, kW, 3 * 16 + k, 16 + k), 0);
  }
  EXPECT_EQ(at(p.cb, cw, 3 * 8 + 2, 8 + 5), 0);
  EXPECT_EQ(at(p.cr, cw, 3 * 8 + 7, 8 + 0), 0);

  // GOB 0, MB 0, Y0: F(0,0) = 600, F(0,1) = 2 * 11 = 22: a horizontal cosine, by hand
  // 75 + 3.889 cos((2x+1) pi / 16) = 79 78 77 76 74 73 72 71 on every row.
  const int row[8] = {79, 78, 77, 76, 74, 73, 72, 71};
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      EXPECT_EQ(at(p.y, kW, x, y), row[x]) << x << "," << y;
    }
  }
  // GOB 0, MB 0, Y1 (x 8..15, y 0..7): F(1,0) = -3 * 11, F(3,0) = 1 * 21.
  for (int y = 0; y < 8; ++y)
  {
    const double f = 600 * basisValue(0, 0, 0, y) - 3 * step(1, 0, 5) * basisValue(1, 0, 0, y) +
                     1 * step(3, 0, 5) * basisValue(3, 0, 0, y);
    for (int x = 0; x < 8; ++x)
    {
      EXPECT_NEAR(at(p.y, kW, 8 + x, y), f, 0.5 + 1e-3) << x << "," << y;
    }
  }
  // GOB 0, MB 1, Cr (x 8..15, y 0..7 of the chroma plane): F(0,0) = 200 * 6, F(7,7) = -5 * 76.
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      const double f = 1200 * basisValue(0, 0, x, y) - 5 * step(7, 7, 5) * basisValue(7, 7, x, y);
      EXPECT_NEAR(at(p.cr, cw, 8 + x, y), f, 0.5 + 1e-3) << x << "," << y;
    }
  }
  // GOB 4, MB 0, Y0: F(0,1) = 64 * 11, clipped to [0, 255].
  for (int x = 0; x < 8; ++x)
  {
    const double f = std::min(255.0, std::max(0.0, 75 + 64 * step(0, 1, 5) * basisValue(0, 1, x, 0)));
    EXPECT_NEAR(at(p.y, kW, x, 4 * 16 + 5), f, 0.5 + 1e-3) << x;
  }
  EXPECT_EQ(at(p.y, kW, 0, 64), 197);  // 75 + 704 * 0.17678 * cos(pi / 16) = 197.06
  EXPECT_EQ(at(p.y, kW, 7, 64), 0);    // 75 - 122.06, clipped
}

TEST(Uvlc, TheDeveloperGuidesWorkedExampleBlockParses)
{
  // The Developer Guide's example (section 7.2.4): the list -26; -3; 0 0 0 0; 7; -5; EOB coded as
  // its step-2 pieces, the DC as its low 10 bits (the printed "final stream" lacks the trailing
  // EOB "01"). The SDK reads the DC unsigned (998), so only the parse is checked: the blocks after
  // it must decode exactly.
  HandStream s;
  s.startCode(0);
  s.bits(2, 2);  // VGA
  s.bits(1, 3);  // 160x120: 10 macroblocks x 7 GOBs coded
  s.bits(0, 3);
  s.bits(1, 5);
  s.bits(77, 32);
  for (int mb = 0; mb < 10; ++mb)
  {
    s.bits("0");
    s.bits(mb == 0 ? 0x81 : 0x80, 8);
    if (mb == 0)
    {
      s.bits("1111100110");
      s.bits("1"), s.bits("00111");         // run 0, level -3
      s.bits("000100"), s.bits("0001110");  // run 4, level 7
      s.bits("1"), s.bits("0001011");       // run 0, level -5
      s.bits("1"), s.bits("01");            // end of block
    }
    else
    {
      s.bits(400, 10);
    }
    for (int b = 1; b < 6; ++b)
    {
      s.bits(static_cast<uint32_t>(100 * b), 10);
    }
  }
  for (int gob = 1; gob < 7; ++gob)
  {
    s.startCode(gob);
    s.bits(1, 5);
    for (int mb = 0; mb < 10; ++mb)
    {
      s.bits("1");  // not coded
    }
  }
  s.startCode(0x1F);
  UvlcDecoder d;
  const YuvPicture p = decodeOne(s.bytes(), d);
  EXPECT_EQ(p.header.width, 160);
  EXPECT_EQ(p.header.height, 120);
  EXPECT_EQ(p.header.frame_number, 77u);
  // Quantizer 1: DC step 2, value = level * 2 / 8.
  EXPECT_EQ(at(p.y, 160, 8, 0), 100 * 2 / 8);   // MB 0, Y1
  EXPECT_EQ(at(p.y, 160, 0, 8), 200 * 2 / 8);   // MB 0, Y2
  EXPECT_EQ(at(p.y, 160, 8, 8), 300 * 2 / 8);   // MB 0, Y3
  EXPECT_EQ(at(p.cb, 80, 0, 0), 400 * 2 / 8);   // MB 0, Cb
  EXPECT_EQ(at(p.cr, 80, 7, 7), 500 * 2 / 8);   // MB 0, Cr
  EXPECT_EQ(at(p.y, 160, 16, 0), 400 * 2 / 8);  // MB 1, Y0
  // MB 0, Y0: F(0,0) = 998 * 2, F(0,1) = -3 * 3, F(0,3) = 7 * 5, F(1,2) = -5 * 5 (quantizer 1).
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      const double f = 998 * step(0, 0, 1) * basisValue(0, 0, x, y) - 3 * step(0, 1, 1) * basisValue(0, 1, x, y) +
                       7 * step(0, 3, 1) * basisValue(0, 3, x, y) - 5 * step(1, 2, 1) * basisValue(1, 2, x, y);
      EXPECT_NEAR(at(p.y, 160, x, y), std::min(255.0, f), 0.5 + 1e-3) << x << "," << y;
    }
  }
  EXPECT_EQ(at(p.y, 160, 0, 0), 247);  // 249.5 - 1.56 + 5.14 - 5.66
  EXPECT_EQ(at(p.y, 160, 0, 16), 0);   // GOB 1 not coded
  EXPECT_EQ(at(p.y, 160, 0, 119), 0);  // uncoded margin (rows 112..119)
}

TEST(Uvlc, InterPictureTypeDecodesLikeIntraAsTheSdkDoes)
{
  // Same macroblock data, header picture type 1 (inter): UVLC has no motion compensation.
  HandStream s;
  s.startCode(0);
  s.bits(1, 2);
  s.bits(1, 3);  // 88x72: 5 macroblocks x 4 GOBs coded
  s.bits(kUvlcPictureInter, 3);
  s.bits(3, 5);
  s.bits(5, 32);
  for (int gob = 0; gob < 4; ++gob)
  {
    if (gob > 0)
    {
      s.startCode(gob);
      s.bits(3, 5);
    }
    for (int mb = 0; mb < 5; ++mb)
    {
      s.bits("0");
      s.bits(0x80, 8);
      for (int b = 0; b < 6; ++b)
      {
        s.bits(static_cast<uint32_t>(50 + gob * 10 + mb), 10);
      }
    }
  }
  s.startCode(0x1F);
  UvlcDecoder d;
  const YuvPicture p = decodeOne(s.bytes(), d);
  EXPECT_EQ(p.header.picture_type, kUvlcPictureInter);
  EXPECT_EQ(p.header.width, 88);
  EXPECT_EQ(p.header.height, 72);
  // DC step 1 + 3 = 4: value = level / 2.
  EXPECT_EQ(at(p.y, 88, 3 * 16 + 1, 2 * 16 + 1), (50 + 20 + 3) * 4 / 8);
  EXPECT_EQ(at(p.y, 88, 85, 10), 0);  // uncoded margin columns 80..87
}

TEST(Uvlc, PictureSplitAtGobBoundariesAcrossDatagrams)
{
  UvlcDecoder whole;
  const YuvPicture ref = decodeOne(buildPicture(0, kGobs, true, true), whole);
  UvlcDecoder d;
  const std::vector<uint8_t> a = buildPicture(0, 4, true, false);
  const std::vector<uint8_t> b = buildPicture(4, kGobs, false, true);
  YuvPicture p;
  EXPECT_EQ(d.decode(a.data(), a.size(), p), UvlcStatus::kIncomplete);
  EXPECT_EQ(d.decode(b.data(), b.size(), p), UvlcStatus::kPicture);
  EXPECT_EQ(p.y, ref.y);
  EXPECT_EQ(p.cb, ref.cb);
  EXPECT_EQ(p.cr, ref.cr);
  EXPECT_EQ(d.totalErrors(), 0u);
}

TEST(Uvlc, EverySizeTheHeaderAllowsRoundTrips)
{
  struct Size
  {
    uint8_t format, resolution;
    int w, h;
  };
  // 4-CIF and larger need more than 31 GOBs, which the 5-bit GOB number cannot address.
  const Size sizes[] = {{1, 1, 88, 72},   {1, 2, 176, 144}, {1, 3, 352, 288},
                        {2, 1, 160, 120}, {2, 2, 320, 240}, {2, 3, 640, 480}};
  for (const Size& s : sizes)
  {
    std::vector<uint8_t> rgb(static_cast<size_t>(s.w) * s.h * 3);
    for (int y = 0; y < s.h; ++y)
    {
      for (int x = 0; x < s.w; ++x)
      {
        uint8_t* p = &rgb[(static_cast<size_t>(y) * s.w + x) * 3];
        p[0] = static_cast<uint8_t>(x * 255 / s.w);
        p[1] = static_cast<uint8_t>(y * 255 / s.h);
        p[2] = static_cast<uint8_t>(128 + 100 * std::sin(x * 0.2) * std::cos(y * 0.15));
      }
    }
    UvlcEncoder enc(UvlcEncoder::Params{2});
    const std::vector<uint8_t> bytes = enc.encodeRgb(rgb.data(), s.w, s.h, static_cast<size_t>(s.w) * 3, 42);
    UvlcDecoder d;
    const YuvPicture p = decodeOne(bytes, d);
    EXPECT_EQ(p.header.format, s.format) << s.w;
    EXPECT_EQ(p.header.resolution, s.resolution) << s.w;
    EXPECT_EQ(p.header.width, s.w);
    EXPECT_EQ(p.header.height, s.h);
    EXPECT_EQ(p.header.quant, 2);
    EXPECT_EQ(p.header.frame_number, 42u);
    // Coded area (whole macroblocks) against the source; the margin of 88x72 and 160x120 is black.
    const int cw = s.w / 16 * 16;
    const int ch = s.h / 16 * 16;
    std::vector<uint8_t> out;
    ASSERT_TRUE(rgbFromYuv(p, 0, 0, s.w, s.h, out));
    std::vector<uint8_t> a;
    std::vector<uint8_t> b;
    for (int y = 0; y < ch; ++y)
    {
      a.insert(a.end(), rgb.begin() + y * s.w * 3, rgb.begin() + (y * s.w + cw) * 3);
      b.insert(b.end(), out.begin() + y * s.w * 3, out.begin() + (y * s.w + cw) * 3);
    }
    EXPECT_GT(psnr8(a.data(), b.data(), a.size()), 30.0) << s.w << "x" << s.h;
    if (ch < s.h)
    {
      EXPECT_EQ(out[(static_cast<size_t>(s.h - 1) * s.w) * 3], 0);
      EXPECT_EQ(p.cb.back(), 128);
    }
    if (cw < s.w)
    {
      EXPECT_EQ(p.y[s.w - 1], 0);
    }
  }
  uint8_t f = 0;
  uint8_t r = 0;
  EXPECT_FALSE(uvlcFormatForSize(174, 144, f, r));
  UvlcEncoder enc;
  std::vector<uint8_t> rgb(174 * 144 * 3);
  EXPECT_THROW(enc.encodeRgb(rgb.data(), 174, 144, 174 * 3, 0), std::invalid_argument);
  EXPECT_THROW(UvlcEncoder(UvlcEncoder::Params{0}), std::invalid_argument);
  EXPECT_THROW(UvlcEncoder(UvlcEncoder::Params{32}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Real photographs: the two H.264 IDR pictures of the AR.Drone 2.0 capture test/data/pave.bin,
// decoded with libavcodec, cropped to the 1.0's two picture sizes.
std::vector<std::vector<uint8_t>> realPictures(uint32_t& width, uint32_t& height)
{
  return captureIdrPictures(std::string(ARDRONE_DRIVER_TEST_DATA) + "/pave.bin", width, height);
}

TEST(Uvlc, RealPhotographsRoundTripAboveThePsnrFloors)
{
  uint32_t width = 0;
  uint32_t height = 0;
  const std::vector<std::vector<uint8_t>> photos = realPictures(width, height);
  ASSERT_EQ(photos.size(), 2u);
  ASSERT_EQ(width, 640u);
  ASSERT_EQ(height, 360u);
  // PSNR floors (RGB, dB) per quantizer; measured: 42.6-44.8 dB at 1, 32.4-33.5 dB at 30.
  const std::pair<int, double> floors[] = {{1, 40.0}, {4, 36.0}, {8, 34.0}, {16, 32.0}, {30, 30.0}};
  // Quantizer 31 (the firmware's default) quantises with the steps of 2.
  for (const std::vector<uint8_t>& photo : photos)
  {
    // The 320x240 stream picture (centre of the frame) and a 176x144 bottom-camera-sized crop.
    const std::vector<uint8_t> qvga = crop(photo, width, 160, 60, 320, 240);
    const std::vector<uint8_t> qcif = crop(photo, width, 40, 100, 176, 144);
    for (const auto& pic : {std::make_pair(&qvga, 320), std::make_pair(&qcif, 176)})
    {
      const int w = pic.second;
      const int h = w == 320 ? 240 : 144;
      double last_psnr = 1e9;
      size_t last_size = SIZE_MAX;
      for (const auto& qf : floors)
      {
        UvlcEncoder enc(UvlcEncoder::Params{qf.first});
        const std::vector<uint8_t> bytes = enc.encodeRgb(pic.first->data(), w, h, static_cast<size_t>(w) * 3, 7);
        UvlcDecoder d;
        const YuvPicture p = decodeOne(bytes, d);
        EXPECT_EQ(p.header.quant, qf.first);
        std::vector<uint8_t> out;
        ASSERT_TRUE(rgbFromYuv(p, 0, 0, w, h, out));
        const double psnr = psnr8(pic.first->data(), out.data(), out.size());
        EXPECT_GT(psnr, qf.second) << w << "x" << h << " quant " << qf.first << ": " << psnr << " dB, " << bytes.size()
                                   << " bytes";
        std::printf("UVLC %dx%d quant %2d: %6zu bytes, PSNR %.2f dB\n", w, h, qf.first, bytes.size(), psnr);
        // Coarser quantizers: smaller pictures, lower PSNR.
        EXPECT_LE(psnr, last_psnr + 0.01) << "quant " << qf.first;
        EXPECT_LT(bytes.size(), last_size) << "quant " << qf.first;
        last_psnr = psnr;
        last_size = bytes.size();
      }
    }
  }
}

TEST(Uvlc, Quantizer31IsTheLegacyTableModeOfQuantizer2)
{
  uint32_t width = 0;
  uint32_t height = 0;
  const std::vector<std::vector<uint8_t>> photos = realPictures(width, height);
  ASSERT_FALSE(photos.empty());
  const std::vector<uint8_t> qcif = crop(photos[0], width, 40, 100, 176, 144);
  UvlcEncoder e2(UvlcEncoder::Params{2});
  UvlcEncoder e31(UvlcEncoder::Params{31});
  UvlcDecoder d;
  const YuvPicture p2 = decodeOne(e2.encodeRgb(qcif.data(), 176, 144, 176 * 3, 5), d);
  const YuvPicture p31 = decodeOne(e31.encodeRgb(qcif.data(), 176, 144, 176 * 3, 5), d);
  EXPECT_EQ(p2.header.quant, 2);
  EXPECT_EQ(p31.header.quant, 31);
  EXPECT_EQ(p2.y, p31.y);
  EXPECT_EQ(p2.cb, p31.cb);
  EXPECT_EQ(p2.cr, p31.cr);
}

TEST(Uvlc, BottomCropOfTheStreamBufferIsItsTopLeftCorner)
{
  uint32_t width = 0;
  uint32_t height = 0;
  const std::vector<std::vector<uint8_t>> photos = realPictures(width, height);
  ASSERT_FALSE(photos.empty());
  const std::vector<uint8_t> qvga = crop(photos[0], width, 160, 60, 320, 240);
  UvlcEncoder enc(UvlcEncoder::Params{1});
  const std::vector<uint8_t> bytes = enc.encodeRgb(qvga.data(), 320, 240, 320 * 3, 1);
  UvlcDecoder d;
  const YuvPicture p = decodeOne(bytes, d);
  std::vector<uint8_t> full;
  std::vector<uint8_t> bottom;
  ASSERT_TRUE(rgbFromYuv(p, 0, 0, 320, 240, full));
  ASSERT_TRUE(rgbFromYuv(p, 0, 0, 176, 144, bottom));
  ASSERT_EQ(bottom.size(), 176u * 144u * 3u);
  EXPECT_EQ(bottom, crop(full, 320, 0, 0, 176, 144));
  std::vector<uint8_t> outside;
  EXPECT_FALSE(rgbFromYuv(p, 200, 0, 176, 144, outside));
}

// The emulator's side (compose the channel's picture, encode) against the driver's (decode, crop
// by channel): each camera image comes back where it belongs. Misplacing a crop by two pixels
// costs far more PSNR than the codec does.
TEST(Uvlc, EveryChannelsCamerasComeBackInPlace)
{
  uint32_t width = 0;
  uint32_t height = 0;
  const std::vector<std::vector<uint8_t>> photos = realPictures(width, height);
  ASSERT_EQ(photos.size(), 2u);
  const std::vector<uint8_t> front = crop(photos[0], width, 160, 60, 320, 240);
  const std::vector<uint8_t> bottom = crop(photos[1], width, 300, 150, 176, 144);
  std::vector<uint8_t> bottom_inset(88 * 72 * 3);
  resizeRgbArea(bottom.data(), 176, 144, bottom_inset.data(), 88, 72, 88 * 3);
  std::vector<uint8_t> front_inset(58 * 42 * 3);
  resizeRgbArea(front.data(), 320, 240, front_inset.data(), 58, 42, 58 * 3);

  UvlcEncoder enc;  // the firmware's default quantizer, 31
  for (int channel = 0; channel < 4; ++channel)
  {
    std::vector<uint8_t> picture;
    int w = 0;
    int h = 0;
    composeArdrone1Picture(channel, front.data(), bottom.data(), picture, w, h);
    EXPECT_EQ(w, channel == 0 || channel == 2 ? 320 : 176);
    UvlcDecoder d;
    const YuvPicture p = decodeOne(enc.encodeRgb(picture.data(), w, h, static_cast<size_t>(w) * 3, 3), d);
    Ardrone1Views v;
    ASSERT_TRUE(ardrone1Views(channel, p.header.width, p.header.height, v)) << channel;
    // Expected content of each view, cut from the inputs.
    struct Check
    {
      CropRect view;
      std::vector<uint8_t> expected;
    };
    std::vector<Check> checks;
    if (channel == 0)
    {
      checks.push_back({v.front, front});
    }
    if (channel == 1)
    {
      checks.push_back({v.bottom, bottom});
    }
    if (channel == 2)
    {
      checks.push_back({v.bottom, bottom_inset});
      checks.push_back({v.front, crop(front, 320, 88, 0, 232, 240)});
    }
    if (channel == 3)
    {
      checks.push_back({v.front, front_inset});
      checks.push_back({v.bottom, crop(bottom, 176, 58, 0, 118, 144)});
    }
    for (const Check& c : checks)
    {
      std::vector<uint8_t> got;
      ASSERT_TRUE(rgbFromYuv(p, c.view.x, c.view.y, c.view.w, c.view.h, got));
      ASSERT_EQ(got.size(), c.expected.size()) << channel;
      const double psnr = psnr8(c.expected.data(), got.data(), got.size());
      // Inset edges carry the neighbouring image through the shared 8x8 blocks: a lower floor.
      EXPECT_GT(psnr, c.view.w < 120 ? 28.0 : 34.0) << "channel " << channel << " view at x " << c.view.x;
      if (c.view.x + c.view.w + 2 <= p.header.width)
      {
        std::vector<uint8_t> shifted;
        ASSERT_TRUE(rgbFromYuv(p, c.view.x + 2, c.view.y, c.view.w, c.view.h, shifted));
        EXPECT_LT(psnr8(c.expected.data(), shifted.data(), shifted.size()), psnr - 3.0) << channel;
      }
    }
  }
  std::vector<uint8_t> out;
  int w = 0;
  int h = 0;
  EXPECT_THROW(composeArdrone1Picture(4, front.data(), bottom.data(), out, w, h), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Transport forms and refusals.
TEST(Uvlc, PaveWrappedPicturesDecodeLikeRawOnes)
{
  const std::vector<uint8_t> raw = buildPicture(0, kGobs, true, true);
  UvlcDecoder d0;
  const YuvPicture ref = decodeOne(raw, d0);
  ardrone_protocol::PaveHeader h;
  h.video_codec = ardrone_protocol::kPaveCodecVlib;
  h.encoded_width = h.display_width = kW;
  h.encoded_height = h.display_height = kH;
  h.frame_number = kFrame;
  for (uint16_t header_size : {64, 68})
  {
    h.header_size = header_size;
    const std::vector<uint8_t> wire = ardrone_protocol::encodePaveFrame(h, raw.data(), raw.size());
    UvlcDecoder d;
    const YuvPicture p = decodeOne(wire, d);
    EXPECT_EQ(p.y, ref.y);
    EXPECT_EQ(p.cr, ref.cr);
    EXPECT_EQ(p.header.frame_number, kFrame);
  }
}

TEST(Uvlc, P264AndOtherCodecsAreRefusedByName)
{
  UvlcDecoder d;
  YuvPicture p;
  // Raw P264: start code 0x40 | gob (22 bits), then a P264 picture header.
  HandStream s;
  s.bits(0x40, 22);
  s.bits(0x12345678, 32);
  const std::vector<uint8_t> p264 = s.bytes();
  const uint32_t w0 = p264[0] | p264[1] << 8 | p264[2] << 16 | static_cast<uint32_t>(p264[3]) << 24;
  EXPECT_EQ(w0 & 0xFFFE7C00u, 0u);  // the SDK's dispatcher sends it to VLIB too ...
  EXPECT_EQ(w0 & 0x8000u, 0u);      // ... and tells it is P264 by bit 15
  EXPECT_EQ(d.decode(p264.data(), p264.size(), p), UvlcStatus::kDropped);
  EXPECT_EQ(d.lastError(), UvlcError::kP264Unsupported);
  EXPECT_NE(std::string(toString(UvlcError::kP264Unsupported)).find("P264"), std::string::npos);

  ardrone_protocol::PaveHeader h;
  h.video_codec = ardrone_protocol::kPaveCodecP264;
  std::vector<uint8_t> wire = ardrone_protocol::encodePaveFrame(h, p264.data(), p264.size());
  EXPECT_EQ(d.decode(wire.data(), wire.size(), p), UvlcStatus::kDropped);
  EXPECT_EQ(d.errorCount(UvlcError::kP264Unsupported), 2u);

  h.video_codec = ardrone_protocol::kPaveCodecMpeg4Avc;
  wire = ardrone_protocol::encodePaveFrame(h, p264.data(), p264.size());
  EXPECT_EQ(d.decode(wire.data(), wire.size(), p), UvlcStatus::kDropped);
  EXPECT_EQ(d.lastError(), UvlcError::kUnsupportedCodec);
  EXPECT_EQ(d.totalErrors(), 3u);

  const std::vector<uint8_t> good = buildPicture(0, kGobs, true, true);
  EXPECT_EQ(d.decode(good.data(), good.size(), p), UvlcStatus::kPicture);
}

// ---------------------------------------------------------------------------------------------
// Malformed input: each reason counted once, the next picture decoded.
void expectDroppedThenRecovers(const std::vector<uint8_t>& bad, UvlcError reason)
{
  UvlcDecoder d;
  YuvPicture p;
  EXPECT_EQ(d.decode(bad.data(), bad.size(), p), UvlcStatus::kDropped) << toString(reason);
  EXPECT_EQ(d.lastError(), reason) << toString(d.lastError()) << ": " << d.lastErrorDetail();
  EXPECT_EQ(d.errorCount(reason), 1u);
  EXPECT_EQ(d.totalErrors(), 1u);
  EXPECT_FALSE(d.lastErrorDetail().empty());
  const std::vector<uint8_t> good = buildPicture(0, kGobs, true, true);
  EXPECT_EQ(d.decode(good.data(), good.size(), p), UvlcStatus::kPicture) << toString(reason);
  EXPECT_EQ(p.header.frame_number, kFrame);
  EXPECT_EQ(d.totalErrors(), 1u);
}

TEST(UvlcMalformed, TruncatedPicture)
{
  std::vector<uint8_t> bytes = buildPicture(0, kGobs, true, true);
  for (size_t cut : {size_t{4}, size_t{12}, size_t{152}, bytes.size() - 8})
  {
    std::vector<uint8_t> b(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut / 4 * 4));
    SCOPED_TRACE("cut at " + std::to_string(cut / 4 * 4) + " of " + std::to_string(bytes.size()));
    expectDroppedThenRecovers(b, UvlcError::kTruncated);
  }
  // Cut on a GOB boundary: kept pending, then counted truncated when the next picture starts.
  const std::vector<uint8_t> part = buildPicture(0, 4, true, false);
  const std::vector<uint8_t> good = buildPicture(0, kGobs, true, true);
  UvlcDecoder d;
  YuvPicture p;
  EXPECT_EQ(d.decode(part.data(), part.size(), p), UvlcStatus::kIncomplete);
  EXPECT_EQ(d.decode(good.data(), good.size(), p), UvlcStatus::kPicture);
  EXPECT_EQ(d.errorCount(UvlcError::kTruncated), 1u);
  // An end code before the last GOB.
  std::vector<uint8_t> early = buildPicture(0, 4, true, true);
  expectDroppedThenRecovers(early, UvlcError::kTruncated);
  expectDroppedThenRecovers({}, UvlcError::kTruncated);
  // A PaVE frame announcing more payload than the datagram holds.
  ardrone_protocol::PaveHeader h;
  h.video_codec = ardrone_protocol::kPaveCodecVlib;
  std::vector<uint8_t> wire = ardrone_protocol::encodePaveFrame(h, good.data(), good.size());
  wire.resize(wire.size() - 100);
  expectDroppedThenRecovers(wire, UvlcError::kTruncated);
}

TEST(UvlcMalformed, BadStartCode)
{
  // Garbage where GOB 1's start code belongs: append a picture made of GOB 0 and a fake code.
  HandStream s;
  s.bits(0xFFFFFFFFu, 32);
  expectDroppedThenRecovers(s.bytes(), UvlcError::kBadStartCode);
  std::vector<uint8_t> bytes = buildPicture(0, kGobs, true, true);
  std::vector<uint8_t> gob0 = buildPicture(0, 1, true, false);
  // GOB 0 ends word-aligned in gob0; put a corrupted start code (0x21 prefix bits flipped) after it.
  HandStream bad;
  bad.bits(0x00FF01u, 22);
  std::vector<uint8_t> tail = bad.bytes();
  gob0.insert(gob0.end(), tail.begin(), tail.end());
  expectDroppedThenRecovers(gob0, UvlcError::kBadStartCode);
}

TEST(UvlcMalformed, GobOutOfOrder)
{
  // GOB 0, then GOB 2.
  std::vector<uint8_t> a = buildPicture(0, 1, true, false);
  std::vector<uint8_t> b = buildPicture(2, kGobs, false, true);
  a.insert(a.end(), b.begin(), b.end());
  expectDroppedThenRecovers(a, UvlcError::kGobOutOfOrder);
  // A GOB without a picture start.
  expectDroppedThenRecovers(buildPicture(3, kGobs, false, true), UvlcError::kGobOutOfOrder);
  // GOB 0 twice is a new picture (the first one truncated), not an order error: covered above.
}

TEST(UvlcMalformed, CoefficientRunPast64)
{
  // One block: position 1 (run 0) then a run of 62 -> position 64.
  HandStream s;
  s.startCode(0);
  s.bits(1, 2);
  s.bits(2, 3);
  s.bits(0, 3);
  s.bits(5, 5);
  s.bits(9, 32);
  s.bits("0");
  s.bits(0x81, 8);
  s.bits(100, 10);
  s.run(0);
  s.level(1);
  s.run(62);
  s.level(1);
  s.endOfBlock();
  expectDroppedThenRecovers(s.bytes(), UvlcError::kRunPast64);
  // A run code longer than the table's (7 leading zeros: runs of 64 and more).
  HandStream t;
  t.startCode(0);
  t.bits(1, 2);
  t.bits(2, 3);
  t.bits(0, 3);
  t.bits(5, 5);
  t.bits(9, 32);
  t.bits("0");
  t.bits(0x81, 8);
  t.bits(100, 10);
  t.bits("00000001000000");
  t.level(1);
  t.bits(0xFFFFFFFFu, 32);
  expectDroppedThenRecovers(t.bytes(), UvlcError::kRunPast64);
}

TEST(UvlcMalformed, BadHeaderAndCodes)
{
  for (const auto& fr : {std::make_pair(0u, 2u), std::make_pair(3u, 2u), std::make_pair(1u, 0u), std::make_pair(1u, 6u),
                         std::make_pair(1u, 4u) /* 4-CIF: 36 GOBs */})
  {
    HandStream s;
    s.startCode(0);
    s.bits(fr.first, 2);
    s.bits(fr.second, 3);
    s.bits(0, 3);
    s.bits(5, 5);
    s.bits(9, 32);
    s.bits(0xFFFFFFFFu, 32);
    expectDroppedThenRecovers(s.bytes(), UvlcError::kBadHeader);
  }
  HandStream q0;
  q0.startCode(0);
  q0.bits(1, 2);
  q0.bits(2, 3);
  q0.bits(0, 3);
  q0.bits(0, 5);  // quantizer 0
  q0.bits(9, 32);
  q0.bits(0xFFFFFFFFu, 32);
  expectDroppedThenRecovers(q0.bytes(), UvlcError::kBadHeader);
  // A level prefix of 13 zeros.
  HandStream l;
  l.startCode(0);
  l.bits(1, 2);
  l.bits(2, 3);
  l.bits(0, 3);
  l.bits(5, 5);
  l.bits(9, 32);
  l.bits("0");
  l.bits(0x81, 8);
  l.bits(100, 10);
  l.run(0);
  l.bits("00000000000001");
  l.bits(0xFFFFFFFFu, 32);
  l.bits(0xFFFFFFFFu, 32);
  expectDroppedThenRecovers(l.bytes(), UvlcError::kBadCode);
}

}  // namespace
}  // namespace ardrone_driver
