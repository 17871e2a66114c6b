#ifndef ARDRONE_EMULATOR_SOCKETS_H
#define ARDRONE_EMULATOR_SOCKETS_H

#include <cstddef>
#include <cstdint>
#include <string>

#include "ardrone_protocol/net.h"

namespace ardrone_emulator
{
// One accepted TCP connection (the drone's side of the video or control stream). Sends never
// raise SIGPIPE; a peer that closed or stalls is reported, not thrown.
class TcpConnection
{
public:
  TcpConnection() = default;
  explicit TcpConnection(int fd, const ardrone_protocol::Endpoint& peer);
  ~TcpConnection();
  TcpConnection(TcpConnection&& other) noexcept;
  TcpConnection& operator=(TcpConnection&& other) noexcept;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  bool open() const
  {
    return fd_ >= 0;
  }
  int fd() const
  {
    return fd_;
  }
  const ardrone_protocol::Endpoint& peer() const
  {
    return peer_;
  }
  // Sends all bytes within timeout_s; false (connection left open) on a timeout or an error.
  bool sendAll(const uint8_t* data, size_t size, double timeout_s);
  // Reads whatever the peer sent (discarded); false when the peer closed the connection or it
  // failed.
  bool drain();
  void close();

private:
  int fd_ = -1;
  ardrone_protocol::Endpoint peer_;
};

// A listening TCP socket with a poll()-based accept.
class TcpListener
{
public:
  TcpListener() = default;
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  // Binds and listens on ipv4:port (0 = ephemeral). Throws std::runtime_error naming the address.
  void listen(const std::string& ipv4, uint16_t port);
  uint16_t localPort() const;
  int fd() const
  {
    return fd_;
  }
  // Waits up to timeout_s for a connection; returns a closed TcpConnection if none came.
  TcpConnection accept(double timeout_s);
  void close();

private:
  int fd_ = -1;
};

// A UDP socket of the drone (navdata, AT): non-blocking receive, so that one thread can serve
// several ports with waitReadable(). Errors are returned, not thrown, except by bind().
class UdpPort
{
public:
  UdpPort() = default;
  ~UdpPort();
  UdpPort(const UdpPort&) = delete;
  UdpPort& operator=(const UdpPort&) = delete;

  // Binds ipv4:port (0 = ephemeral). Throws std::runtime_error naming the address.
  void bind(const std::string& ipv4, uint16_t port);
  uint16_t localPort() const;
  int fd() const
  {
    return fd_;
  }
  // Reads one waiting datagram (truncated to capacity); false when none is waiting.
  bool receive(uint8_t* buffer, size_t capacity, size_t* size, ardrone_protocol::Endpoint* from);
  bool sendTo(const ardrone_protocol::Endpoint& to, const uint8_t* data, size_t size);
  void close();

private:
  int fd_ = -1;
};

// Waits up to timeout_s until one of the file descriptors (< 0 entries are ignored) is readable;
// returns the index of the first readable one, or -1.
int waitReadable(const int* fds, size_t count, double timeout_s);

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_SOCKETS_H
