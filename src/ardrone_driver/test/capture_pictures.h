#ifndef ARDRONE_DRIVER_TEST_CAPTURE_PICTURES_H
#define ARDRONE_DRIVER_TEST_CAPTURE_PICTURES_H

// Real photographs for the UVLC codec's tests and benchmark: the H.264 IDR pictures of the AR.Drone
// 2.0 capture test/data/pave.bin, decoded with this package's VideoDecoder, and packed rgb8 crops of
// them (the 1.0's picture sizes).
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
// The IDR pictures of the PaVE capture at `path` (rgb8, width x height each); empty when the file
// cannot be read or holds none.
inline std::vector<std::vector<uint8_t>> captureIdrPictures(const std::string& path, uint32_t& width, uint32_t& height)
{
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ardrone_protocol::PaveParser parser;
  parser.feed(d.data(), d.size());
  VideoDecoder decoder;
  std::vector<std::vector<uint8_t>> idr;
  ardrone_protocol::PaveFrame f;
  while (parser.next(f))
  {
    DecodedImage img;
    if (decoder.decode(f, img) == VideoDecodeStatus::kImage && f.header.frame_type == ardrone_protocol::kPaveFrameIdr)
    {
      idr.push_back(img.rgb);
      width = img.width;
      height = img.height;
    }
  }
  return idr;
}

// The w x h rectangle at (x0, y0) of a packed rgb8 picture `width` pixels wide.
inline std::vector<uint8_t> crop(const std::vector<uint8_t>& rgb, uint32_t width, int x0, int y0, int w, int h)
{
  std::vector<uint8_t> out;
  for (int y = y0; y < y0 + h; ++y)
  {
    const auto row = rgb.begin() + (static_cast<size_t>(y) * width + x0) * 3;
    out.insert(out.end(), row, row + w * 3);
  }
  return out;
}

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_TEST_CAPTURE_PICTURES_H
