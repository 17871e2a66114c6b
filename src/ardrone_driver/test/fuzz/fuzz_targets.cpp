#include "fuzz_targets.h"

#include <algorithm>
#include <string>
#include <vector>

#include "ardrone_driver/drone_link.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
namespace
{
bool commandsAreWellFormed(const std::vector<std::string>& commands)
{
  ardrone_protocol::AtParser parser;
  size_t parsed = 0;
  for (const std::string& d : ardrone_protocol::packDatagrams(commands))
  {
    if (d.size() > ardrone_protocol::kMaxAtDatagramBytes)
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
  ardrone_protocol::NavdataPacket p;
  ardrone_protocol::NavdataStats stats;
  const ardrone_protocol::NavdataStatus status = ardrone_protocol::decodeNavdata(data, size, p, &stats);
  if (stats.accepted() + stats.dropped() != 1)
  {
    return false;
  }
  if (status == ardrone_protocol::NavdataStatus::kOk)
  {
    const std::vector<uint8_t> e = ardrone_protocol::encodeNavdata(p);
    ardrone_protocol::NavdataPacket q;
    if (ardrone_protocol::decodeNavdata(e.data(), e.size(), q) != ardrone_protocol::NavdataStatus::kOk ||
        ardrone_protocol::encodeNavdata(q) != e || q.options_present != p.options_present || q.state != p.state ||
        q.sequence != p.sequence)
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
    ardrone_protocol::NavdataPacket packet;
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
  ardrone_protocol::PaveParser::Params params;
  params.max_payload_bytes = 4096;
  ardrone_protocol::PaveParser parser(params);
  const size_t chunk = 1 + data[0];
  ardrone_protocol::PaveFrame frame;
  for (size_t i = 1; i < size; i += chunk)
  {
    parser.feed(data + i, std::min(chunk, size - i));
    while (parser.next(frame))
    {
      if (frame.payload.size() != frame.header.payload_size ||
          frame.header.header_size < ardrone_protocol::kPaveMinHeaderBytes ||
          frame.payload.size() > params.max_payload_bytes)
      {
        return false;
      }
      const std::vector<uint8_t> wire =
          ardrone_protocol::encodePaveFrame(frame.header, frame.payload.data(), frame.payload.size());
      ardrone_protocol::PaveParser again(params);
      again.feed(wire.data(), wire.size());
      ardrone_protocol::PaveFrame back;
      if (!again.next(back) || back.payload != frame.payload || back.header.frame_number != frame.header.frame_number ||
          back.header.extra != frame.header.extra || again.bufferedBytes() != 0)
      {
        return false;
      }
    }
    if (parser.bufferedBytes() > params.max_payload_bytes + ardrone_protocol::kPaveMaxHeaderBytes + chunk)
    {
      return false;
    }
  }
  return true;
}

bool fuzzAt(const uint8_t* data, size_t size)
{
  ardrone_protocol::AtParser parser;
  const std::vector<ardrone_protocol::AtCommand> cmds = parser.parse(data, size);
  if (static_cast<size_t>(std::count(data, data + size, '\r')) < cmds.size())
  {
    return false;
  }
  for (const ardrone_protocol::AtCommand& c : cmds)
  {
    ardrone_protocol::AtEncoder encoder(c.sequence);
    std::string key;
    std::string value;
    ardrone_protocol::PcmdArgs pcmd;
    std::string again;
    if (ardrone_protocol::decodeConfig(c, key, value))
    {
      if (key.find_first_of("\r\n") != std::string::npos || value.find_first_of("\r\n") != std::string::npos)
      {
        continue;  // the encoder refuses these; the parser may accept an LF inside quotes
      }
      again = encoder.config(key, value);
      std::string k2;
      std::string v2;
      ardrone_protocol::AtParser p2;
      const std::vector<ardrone_protocol::AtCommand> back = p2.parse(again);
      if (back.size() != 1 || !ardrone_protocol::decodeConfig(back[0], k2, v2) || k2 != key || v2 != value ||
          back[0].sequence != c.sequence)
      {
        return false;
      }
    }
    else if (ardrone_protocol::decodePcmd(c, pcmd))
    {
      again = c.name == "PCMD" ? encoder.pcmd(pcmd) : encoder.pcmdMag(pcmd);
      ardrone_protocol::AtParser p2;
      const std::vector<ardrone_protocol::AtCommand> back = p2.parse(again);
      ardrone_protocol::PcmdArgs b;
      if (back.size() != 1 || !ardrone_protocol::decodePcmd(back[0], b) || b.flag != pcmd.flag ||
          ardrone_protocol::floatAsInt32(b.roll) != ardrone_protocol::floatAsInt32(pcmd.roll) ||
          ardrone_protocol::floatAsInt32(b.pitch) != ardrone_protocol::floatAsInt32(pcmd.pitch) ||
          ardrone_protocol::floatAsInt32(b.gaz) != ardrone_protocol::floatAsInt32(pcmd.gaz) ||
          ardrone_protocol::floatAsInt32(b.yaw) != ardrone_protocol::floatAsInt32(pcmd.yaw) ||
          ardrone_protocol::floatAsInt32(b.psi) != ardrone_protocol::floatAsInt32(pcmd.psi))
      {
        return false;
      }
    }
  }
  return true;
}

}  // namespace ardrone_driver
