#ifndef ARDRONE_EMULATOR_FAULT_INJECTION_H
#define ARDRONE_EMULATOR_FAULT_INJECTION_H

#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "ardrone_emulator/emulator.h"
#include "ardrone_emulator/sockets.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_emulator
{
// Navdata faults for the client's tests, on top of the Emulator's own Wi-Fi outage (setLinkUp) and
// reboot (rebootFirmware), so that a driver can be tested against the real protocol emulator
// instead of a hand-written fake drone:
//  - crafted values: an override rewrites every outgoing packet (decoded, changed, encoded again
//    with a valid checksum), e.g. to pin the battery or the attitude to known numbers;
//  - a navdata pause: packets are dropped while AT, triggers, video and control go on (the drone
//    answers nothing on the navdata port, the rest of the link is up);
//  - malformed data from the drone's own navdata port: the next packets replaced by given bytes;
//  - foreign sources: a datagram sent to the current navdata client from another port of the
//    drone's address, or from another address (foreign_ip, which must be local: 127.0.0.2 works on
//    loopback) with the navdata port.
// Installs the Emulator's navdata filter: construct it before Emulator::start(), keep it alive
// while the emulator runs. Thread-safe.
class NavdataFaults
{
public:
  enum class ForeignSource
  {
    kOtherPort,     // the drone's address, another port
    kOtherAddress,  // foreign_ip, the drone's navdata port
  };
  struct Counters
  {
    uint64_t overridden = 0;  // packets rewritten by the override
    uint64_t paused = 0;      // packets dropped while paused
    uint64_t replaced = 0;    // packets replaced by injected bytes
    uint64_t foreign_sent = 0;
  };

  explicit NavdataFaults(Emulator* emulator, std::string foreign_ip = "127.0.0.2");

  // f(packet) for every packet (bootstrap ones included: f may test the state word); null = off.
  void setOverride(std::function<void(ardrone_protocol::NavdataPacket& packet)> f);
  void setPaused(bool paused);
  // The next `count` packets are replaced by `bytes` (sent as they are: no checksum fixed).
  void replaceNext(const std::vector<uint8_t>& bytes, int count = 1);
  // Sends `bytes` to the emulator's navdata client; false when it has none or the send failed.
  // Throws std::runtime_error when the foreign socket cannot be bound.
  bool sendForeign(const std::vector<uint8_t>& bytes, ForeignSource source);
  Counters counters() const;

private:
  bool filter(std::vector<uint8_t>& datagram);

  Emulator* emulator_;
  std::string foreign_ip_;
  mutable std::mutex mutex_;
  std::function<void(ardrone_protocol::NavdataPacket&)> override_;
  bool paused_ = false;
  std::deque<std::vector<uint8_t>> replacements_;
  Counters counters_;
  UdpPort other_port_;
  UdpPort other_address_;
};

// AR.Drone 1.0 video faults (drone_model 1: UVLC pictures over UDP) for the client's tests:
//  - garbage: every n-th datagram replaced by given bytes (a client must count it and drop it);
//  - a video pause: no picture reaches the client (lost on the way) while navdata, AT and control
//    go on, so that the client's wake-up re-send after its read timeout can be seen (the emulator's
//    status counts every wake-up as a video connection).
// Installs the Emulator's video filter: construct it before Emulator::start(), keep it alive while
// the emulator runs. Throws std::invalid_argument for an emulator that is not a 1.0. Thread-safe.
class VideoFaults
{
public:
  struct Counters
  {
    uint64_t replaced = 0;  // datagrams replaced by the garbage bytes
    uint64_t paused = 0;    // datagrams lost while paused
  };

  explicit VideoFaults(Emulator* emulator);

  // From now on every n-th datagram (n >= 1) is `bytes` instead of the picture; n = 0 turns it off.
  void replaceEvery(int n, const std::vector<uint8_t>& bytes);
  void setPaused(bool paused);
  Counters counters() const;

private:
  bool filter(std::vector<uint8_t>& datagram);

  mutable std::mutex mutex_;
  int every_ = 0;
  std::vector<uint8_t> garbage_;
  uint64_t seen_ = 0;  // datagrams since replaceEvery()
  bool paused_ = false;
  Counters counters_;
};

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_FAULT_INJECTION_H
