#include "fuzz_targets.h"

#include <algorithm>
#include <string>
#include <vector>

#include "ardrone_driver/at_commands.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_driver/navdata.h"
#include "ardrone_driver/pave.h"

namespace ardrone_driver
{
namespace
{
bool commandsAreWellFormed(const std::vector<std::string>& commands)
{
  AtParser parser;
  size_t parsed = 0;
  for (const std::string& d : packDatagrams(commands))
  {
    if (d.size() > kMaxAtDatagramBytes)
    {
      return false;
    }
    parsed += parser.parse(d).size();
  }
  return parser.totalErrors() == 0 && parsed == commands.size();
}
}  // namespace

bool fuzzNavdata(const uint8_t* data, size_t size)
{
  NavdataPacket p;
  NavdataStats stats;
  const NavdataStatus status = decodeNavdata(data, size, p, &stats);
  if (stats.accepted() + stats.dropped() != 1)
  {
    return false;
  }
  if (status == NavdataStatus::kOk)
  {
    const std::vector<uint8_t> e = encodeNavdata(p);
    NavdataPacket q;
    if (decodeNavdata(e.data(), e.size(), q) != NavdataStatus::kOk || encodeNavdata(q) != e ||
        q.options_present != p.options_present || q.state != p.state || q.sequence != p.sequence)
    {
      return false;
    }
  }

  // Stateful: the input as datagrams, each prefixed by a byte h giving its length 16 h + 1, with a
  // tick (h % 64 ms later) after each; at most 32 datagrams, to keep each run short.
  DroneLink link{DroneLink::Params{}};
  double now = 0.0;
  size_t at = 0;
  for (int n = 0; n < 32 && at < size; ++n)
  {
    const uint8_t h = data[at++];
    const size_t len = std::min<size_t>(static_cast<size_t>(h) * 16 + 1, size - at);
    NavdataPacket packet;
    link.onNavdataDatagram(data + at, len, now, packet);
    at += len;
    now += 0.001 * (h % 64);
    if (!commandsAreWellFormed(link.tick(now).commands))
    {
      return false;
    }
    link.takeEvents();
  }
  return true;
}

bool fuzzPave(const uint8_t* data, size_t size)
{
  if (size < 1)
  {
    return true;
  }
  PaveParser::Params params;
  params.max_payload_bytes = 4096;
  PaveParser parser(params);
  const size_t chunk = 1 + data[0];
  PaveFrame frame;
  for (size_t i = 1; i < size; i += chunk)
  {
    parser.feed(data + i, std::min(chunk, size - i));
    while (parser.next(frame))
    {
      if (frame.payload.size() != frame.header.payload_size || frame.header.header_size < kPaveMinHeaderBytes ||
          frame.payload.size() > params.max_payload_bytes)
      {
        return false;
      }
      const std::vector<uint8_t> wire = encodePaveFrame(frame.header, frame.payload.data(), frame.payload.size());
      PaveParser again(params);
      again.feed(wire.data(), wire.size());
      PaveFrame back;
      if (!again.next(back) || back.payload != frame.payload || back.header.frame_number != frame.header.frame_number ||
          back.header.extra != frame.header.extra || again.bufferedBytes() != 0)
      {
        return false;
      }
    }
    if (parser.bufferedBytes() > params.max_payload_bytes + kPaveMaxHeaderBytes + chunk)
    {
      return false;
    }
  }
  return true;
}

bool fuzzAt(const uint8_t* data, size_t size)
{
  AtParser parser;
  const std::vector<AtCommand> cmds = parser.parse(data, size);
  if (static_cast<size_t>(std::count(data, data + size, '\r')) < cmds.size())
  {
    return false;
  }
  for (const AtCommand& c : cmds)
  {
    AtEncoder encoder(c.sequence);
    std::string key;
    std::string value;
    PcmdArgs pcmd;
    std::string again;
    if (decodeConfig(c, key, value))
    {
      if (key.find_first_of("\r\n") != std::string::npos || value.find_first_of("\r\n") != std::string::npos)
      {
        continue;  // the encoder refuses these; the parser may accept an LF inside quotes
      }
      again = encoder.config(key, value);
      std::string k2;
      std::string v2;
      AtParser p2;
      const std::vector<AtCommand> back = p2.parse(again);
      if (back.size() != 1 || !decodeConfig(back[0], k2, v2) || k2 != key || v2 != value ||
          back[0].sequence != c.sequence)
      {
        return false;
      }
    }
    else if (decodePcmd(c, pcmd))
    {
      again = c.name == "PCMD" ? encoder.pcmd(pcmd) : encoder.pcmdMag(pcmd);
      AtParser p2;
      const std::vector<AtCommand> back = p2.parse(again);
      PcmdArgs b;
      if (back.size() != 1 || !decodePcmd(back[0], b) || b.flag != pcmd.flag ||
          floatAsInt32(b.roll) != floatAsInt32(pcmd.roll) || floatAsInt32(b.pitch) != floatAsInt32(pcmd.pitch) ||
          floatAsInt32(b.gaz) != floatAsInt32(pcmd.gaz) || floatAsInt32(b.yaw) != floatAsInt32(pcmd.yaw) ||
          floatAsInt32(b.psi) != floatAsInt32(pcmd.psi))
      {
        return false;
      }
    }
  }
  return true;
}

}  // namespace ardrone_driver
