#include "ardrone_emulator/sockets.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace ardrone_emulator
{
namespace
{
int toMs(double timeout_s)
{
  return timeout_s <= 0.0 ? 0 : static_cast<int>(timeout_s * 1000.0 + 0.5);
}
}  // namespace

int waitReadable(const int* fds, size_t count, double timeout_s)
{
  std::vector<pollfd> p;
  std::vector<size_t> index;
  for (size_t i = 0; i < count; ++i)
  {
    if (fds[i] >= 0)
    {
      p.push_back(pollfd{fds[i], POLLIN, 0});
      index.push_back(i);
    }
  }
  // ppoll: nanosecond timeouts, so that a 5 ms pacing loop neither oversleeps nor spins.
  const double t = std::max(0.0, timeout_s);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t);
  ts.tv_nsec = static_cast<long>((t - static_cast<double>(ts.tv_sec)) * 1e9);  // NOLINT(runtime/int)
  if (::ppoll(p.empty() ? nullptr : p.data(), p.size(), &ts, nullptr) <= 0)
  {
    return -1;
  }
  for (size_t i = 0; i < p.size(); ++i)
  {
    if (p[i].revents != 0)
    {
      return static_cast<int>(index[i]);
    }
  }
  return -1;
}

TcpConnection::TcpConnection(int fd, const ardrone_protocol::Endpoint& peer) : fd_(fd), peer_(peer) {}

TcpConnection::~TcpConnection()
{
  close();
}

TcpConnection::TcpConnection(TcpConnection&& other) noexcept : fd_(other.fd_), peer_(other.peer_)
{
  other.fd_ = -1;
}

TcpConnection& TcpConnection::operator=(TcpConnection&& other) noexcept
{
  if (this != &other)
  {
    close();
    fd_ = other.fd_;
    peer_ = other.peer_;
    other.fd_ = -1;
  }
  return *this;
}

void TcpConnection::close()
{
  if (fd_ >= 0)
  {
    ::close(fd_);
    fd_ = -1;
  }
}

bool TcpConnection::sendAll(const uint8_t* data, size_t size, double timeout_s)
{
  if (fd_ < 0)
  {
    return false;
  }
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  size_t sent = 0;
  while (sent < size)
  {
    const ssize_t n = ::send(fd_, data + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0)
    {
      sent += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
    {
      return false;
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0)
    {
      return false;
    }
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, toMs(left));
  }
  return true;
}

bool TcpConnection::drain()
{
  if (fd_ < 0)
  {
    return false;
  }
  uint8_t buffer[1024];
  while (true)
  {
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), MSG_DONTWAIT);
    if (n > 0)
    {
      continue;
    }
    if (n == 0)
    {
      return false;
    }
    return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
  }
}

UdpPort::~UdpPort()
{
  close();
}

void UdpPort::close()
{
  if (fd_ >= 0)
  {
    ::close(fd_);
    fd_ = -1;
  }
}

void UdpPort::bind(const std::string& ipv4, uint16_t port)
{
  close();
  const std::string where = "UDP " + ipv4 + ":" + std::to_string(port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (inet_pton(AF_INET, ipv4.c_str(), &addr.sin_addr) != 1)
  {
    throw std::runtime_error(where + ": not an IPv4 address");
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0)
  {
    throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0)
  {
    const std::string error = std::strerror(errno);
    close();
    throw std::runtime_error(where + ": cannot bind: " + error);
  }
}

uint16_t UdpPort::localPort() const
{
  sockaddr_in addr{};
  socklen_t len = sizeof(addr);
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
  {
    return 0;
  }
  return ntohs(addr.sin_port);
}

bool UdpPort::receive(uint8_t* buffer, size_t capacity, size_t* size, ardrone_protocol::Endpoint* from)
{
  if (fd_ < 0)
  {
    return false;
  }
  while (true)
  {
    sockaddr_in addr{};
    socklen_t len = sizeof(addr);
    const ssize_t n = ::recvfrom(fd_, buffer, capacity, 0, reinterpret_cast<sockaddr*>(&addr), &len);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      // EAGAIN: nothing waiting; ECONNREFUSED (an ICMP error from an earlier send): nothing to read.
      return false;
    }
    *size = static_cast<size_t>(n);
    from->address = ntohl(addr.sin_addr.s_addr);
    from->port = ntohs(addr.sin_port);
    return true;
  }
}

bool UdpPort::sendTo(const ardrone_protocol::Endpoint& to, const uint8_t* data, size_t size)
{
  if (fd_ < 0)
  {
    return false;
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(to.address);
  addr.sin_port = htons(to.port);
  const ssize_t n = ::sendto(fd_, data, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr));
  return n == static_cast<ssize_t>(size);
}

TcpListener::~TcpListener()
{
  close();
}

void TcpListener::close()
{
  if (fd_ >= 0)
  {
    ::close(fd_);
    fd_ = -1;
  }
}

void TcpListener::listen(const std::string& ipv4, uint16_t port)
{
  close();
  const std::string where = "TCP " + ipv4 + ":" + std::to_string(port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (inet_pton(AF_INET, ipv4.c_str(), &addr.sin_addr) != 1)
  {
    throw std::runtime_error(where + ": not an IPv4 address");
  }
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
  {
    throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  }
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0 || ::listen(fd_, 4) != 0)
  {
    const std::string error = std::strerror(errno);
    close();
    throw std::runtime_error(where + ": cannot listen: " + error);
  }
}

uint16_t TcpListener::localPort() const
{
  sockaddr_in addr{};
  socklen_t len = sizeof(addr);
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
  {
    return 0;
  }
  return ntohs(addr.sin_port);
}

TcpConnection TcpListener::accept(double timeout_s)
{
  if (fd_ < 0 || waitReadable(&fd_, 1, timeout_s) != 0)
  {
    return TcpConnection();
  }
  sockaddr_in addr{};
  socklen_t len = sizeof(addr);
  const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&addr), &len, SOCK_CLOEXEC);
  if (fd < 0)
  {
    return TcpConnection();
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  ardrone_protocol::Endpoint peer;
  peer.address = ntohl(addr.sin_addr.s_addr);
  peer.port = ntohs(addr.sin_port);
  return TcpConnection(fd, peer);
}

}  // namespace ardrone_emulator
