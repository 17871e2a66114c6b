#ifndef ARDRONE_PROTOCOL_NET_H
#define ARDRONE_PROTOCOL_NET_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace ardrone_protocol
{
// An IPv4 address and port (host byte order).
struct Endpoint
{
  uint32_t address = 0;
  uint16_t port = 0;

  bool operator==(const Endpoint& o) const
  {
    return address == o.address && port == o.port;
  }
  bool operator!=(const Endpoint& o) const
  {
    return !(*this == o);
  }
  std::string toString() const;
};

// Parses a dotted-quad IPv4 address; throws std::invalid_argument on anything else.
Endpoint makeEndpoint(const std::string& ipv4, uint16_t port);

enum class IoResult
{
  kData,
  kTimeout,
  kClosed,  // TCP peer closed the connection
  kError,
};

// Blocking UDP socket with receive timeouts (poll). Errors are returned, never thrown, except by
// the constructor and bind() (setup errors).
class UdpSocket
{
public:
  UdpSocket();
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Binds to ipv4:port (port 0 = ephemeral). Throws std::runtime_error naming the address on failure.
  void bind(const std::string& ipv4, uint16_t port);
  uint16_t localPort() const;
  // Sets IP_TOS (the SDK marks AT traffic IPTOS_PREC_NETCONTROL) and the send buffer size in bytes.
  void setTos(int tos);
  void setSendBuffer(int bytes);
  bool sendTo(const Endpoint& to, const uint8_t* data, size_t size);
  // Waits up to timeout_s for one datagram. On kData, `size` is its length and `from` its sender;
  // a datagram longer than `capacity` is truncated to it.
  IoResult receive(uint8_t* buffer, size_t capacity, size_t& size, Endpoint& from, double timeout_s);
  const std::string& lastError() const
  {
    return last_error_;
  }

private:
  int fd_ = -1;
  std::string last_error_;
};

// Blocking TCP client with connect and receive timeouts.
class TcpClient
{
public:
  TcpClient() = default;
  ~TcpClient();
  TcpClient(const TcpClient&) = delete;
  TcpClient& operator=(const TcpClient&) = delete;

  bool connect(const Endpoint& to, double timeout_s);
  void close();
  bool connected() const
  {
    return fd_ >= 0;
  }
  bool sendAll(const uint8_t* data, size_t size);
  // Waits up to timeout_s; on kData `size` bytes were read into buffer.
  IoResult receive(uint8_t* buffer, size_t capacity, size_t& size, double timeout_s);
  const std::string& lastError() const
  {
    return last_error_;
  }

private:
  int fd_ = -1;
  std::string last_error_;
};

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_NET_H
