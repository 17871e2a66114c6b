#include "uvlc_fuzz_target.h"

#include <algorithm>
#include <vector>

#include "ardrone_protocol/pave.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_driver
{
namespace
{
using ardrone_protocol::kUvlcMaxGobs;
using ardrone_protocol::kUvlcPictureInter;
using ardrone_protocol::UvlcDecoder;
using ardrone_protocol::UvlcEncoder;
using ardrone_protocol::UvlcError;
using ardrone_protocol::uvlcPictureSize;
using ardrone_protocol::UvlcStatus;
using ardrone_protocol::YuvPicture;
// A decoded picture is self-consistent: the size its header names, planes of that size.
bool pictureIsConsistent(const YuvPicture& p)
{
  uint16_t w = 0;
  uint16_t h = 0;
  if (!uvlcPictureSize(p.header.format, p.header.resolution, w, h) || w != p.header.width || h != p.header.height)
  {
    return false;
  }
  const size_t c = static_cast<size_t>(w / 2) * (h / 2);
  return p.header.quant >= 1 && p.header.quant <= 31 && p.header.picture_type <= kUvlcPictureInter &&
         p.y.size() == static_cast<size_t>(w) * h && p.cb.size() == c && p.cr.size() == c && h / 16 <= kUvlcMaxGobs;
}
}  // namespace

bool fuzzUvlc(const uint8_t* data, size_t size)
{
  if (size < 1)
  {
    return true;
  }
  const uint8_t mode = data[0];
  const bool pave = (mode & 0x80) != 0;
  const size_t pieces = 1 + (mode & 3);
  ++data;
  --size;
  const size_t piece = std::max<size_t>(4, (size / pieces + 3) / 4 * 4);

  UvlcDecoder decoder;
  YuvPicture picture;
  for (size_t at = 0; at < size || at == 0; at += piece)
  {
    const size_t len = std::min(piece, size - at);
    std::vector<uint8_t> datagram(data + at, data + at + len);
    if (pave)
    {
      ardrone_protocol::PaveHeader h;
      h.video_codec = ardrone_protocol::kPaveCodecVlib;
      datagram = ardrone_protocol::encodePaveFrame(h, datagram.data(), datagram.size());
    }
    const uint64_t errors = decoder.totalErrors();
    const uint64_t pictures = decoder.picturesDecoded();
    const UvlcStatus s = decoder.decode(datagram.data(), datagram.size(), picture);
    switch (s)
    {
      case UvlcStatus::kPicture:
        if (decoder.picturesDecoded() != pictures + 1 || !pictureIsConsistent(picture))
        {
          return false;
        }
        break;
      case UvlcStatus::kDropped:
        if (decoder.totalErrors() <= errors || decoder.lastError() == UvlcError::kCount ||
            decoder.lastErrorDetail().empty() || decoder.picturesDecoded() != pictures)
        {
          return false;
        }
        break;
      case UvlcStatus::kIncomplete:
        if (decoder.picturesDecoded() != pictures)
        {
          return false;
        }
        break;
    }
    if (s == UvlcStatus::kPicture && picture.header.width <= 320)
    {
      // What decodes re-encodes, and the re-encoded picture decodes again, to the same size.
      UvlcEncoder encoder(UvlcEncoder::Params{1 + picture.header.quant % 30});
      const std::vector<uint8_t> again = encoder.encode(picture, picture.header.frame_number);
      UvlcDecoder d2;
      YuvPicture back;
      if (d2.decode(again.data(), again.size(), back) != UvlcStatus::kPicture ||
          back.header.width != picture.header.width || back.header.height != picture.header.height ||
          back.header.frame_number != picture.header.frame_number)
      {
        return false;
      }
    }
    if (len == 0)
    {
      break;
    }
  }
  return true;
}

}  // namespace ardrone_driver
