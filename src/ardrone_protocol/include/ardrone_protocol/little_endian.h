#ifndef ARDRONE_PROTOCOL_LITTLE_ENDIAN_H
#define ARDRONE_PROTOCOL_LITTLE_ENDIAN_H

#include <cstdint>

namespace ardrone_protocol
{
// Little-endian loads and stores of the AR.Drone's wire formats (navdata, PaVE), independent of
// the host's byte order and alignment.
inline uint16_t loadU16(const uint8_t* p)
{
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

inline uint32_t loadU32(const uint8_t* p)
{
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) | (static_cast<uint32_t>(p[2]) << 16) |
         (static_cast<uint32_t>(p[3]) << 24);
}

inline void storeU16(uint8_t* p, uint16_t v)
{
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}

inline void storeU32(uint8_t* p, uint32_t v)
{
  for (int i = 0; i < 4; ++i)
  {
    p[i] = static_cast<uint8_t>((v >> (8 * i)) & 0xFF);
  }
}

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_LITTLE_ENDIAN_H
