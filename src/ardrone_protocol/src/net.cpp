#include "ardrone_protocol/net.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/ip.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ardrone_protocol
{
namespace
{
sockaddr_in toSockaddr(const Endpoint& e)
{
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

int timeoutMs(double timeout_s)
{
  if (!(timeout_s > 0.0))
  {
    return 0;
  }
  return static_cast<int>(std::ceil(timeout_s * 1000.0));
}

std::string errnoText(const char* what)
{
  return std::string(what) + ": " + std::strerror(errno);
}

// poll() for readability; retries on EINTR.
IoResult waitReadable(int fd, double timeout_s, std::string& error)
{
  pollfd p{};
  p.fd = fd;
  p.events = POLLIN;
  while (true)
  {
    const int r = ::poll(&p, 1, timeoutMs(timeout_s));
    if (r > 0)
    {
      return IoResult::kData;
    }
    if (r == 0)
    {
      return IoResult::kTimeout;
    }
    if (errno != EINTR)
    {
      error = errnoText("poll");
      return IoResult::kError;
    }
  }
}
}  // namespace

std::string Endpoint::toString() const
{
  char buf[INET_ADDRSTRLEN] = {0};
  const in_addr a{htonl(address)};
  inet_ntop(AF_INET, &a, buf, sizeof(buf));
  return std::string(buf) + ":" + std::to_string(port);
}

Endpoint makeEndpoint(const std::string& ipv4, uint16_t port)
{
  in_addr a{};
  if (inet_pton(AF_INET, ipv4.c_str(), &a) != 1)
  {
    throw std::invalid_argument("not a dotted-quad IPv4 address: '" + ipv4 + "'");
  }
  Endpoint e;
  e.address = ntohl(a.s_addr);
  e.port = port;
  return e;
}

UdpSocket::UdpSocket()
{
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
  {
    throw std::runtime_error(errnoText("socket(UDP)"));
  }
}

UdpSocket::~UdpSocket()
{
  if (fd_ >= 0)
  {
    ::close(fd_);
  }
}

void UdpSocket::bind(const std::string& ipv4, uint16_t port)
{
  const sockaddr_in a = toSockaddr(makeEndpoint(ipv4, port));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0)
  {
    throw std::runtime_error(errnoText(("bind UDP " + ipv4 + ":" + std::to_string(port)).c_str()));
  }
}

uint16_t UdpSocket::localPort() const
{
  sockaddr_in a{};
  socklen_t len = sizeof(a);
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
  {
    return 0;
  }
  return ntohs(a.sin_port);
}

void UdpSocket::setTos(int tos)
{
  ::setsockopt(fd_, IPPROTO_IP, IP_TOS, &tos, sizeof(tos));
}

void UdpSocket::setSendBuffer(int bytes)
{
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &bytes, sizeof(bytes));
}

bool UdpSocket::sendTo(const Endpoint& to, const uint8_t* data, size_t size)
{
  const sockaddr_in a = toSockaddr(to);
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
  if (n < 0 || static_cast<size_t>(n) != size)
  {
    last_error_ = errnoText(("sendto " + to.toString()).c_str());
    return false;
  }
  return true;
}

IoResult UdpSocket::receive(uint8_t* buffer, size_t capacity, size_t& size, Endpoint& from, double timeout_s)
{
  const IoResult w = waitReadable(fd_, timeout_s, last_error_);
  if (w != IoResult::kData)
  {
    return w;
  }
  sockaddr_in a{};
  socklen_t len = sizeof(a);
  const ssize_t n = ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&a), &len);
  if (n < 0)
  {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
    {
      return IoResult::kTimeout;
    }
    // ECONNREFUSED after an ICMP port-unreachable: the peer is not listening (yet).
    last_error_ = errnoText("recvfrom");
    return IoResult::kError;
  }
  size = static_cast<size_t>(n);
  from.address = ntohl(a.sin_addr.s_addr);
  from.port = ntohs(a.sin_port);
  return IoResult::kData;
}

TcpClient::~TcpClient()
{
  close();
}

void TcpClient::close()
{
  if (fd_ >= 0)
  {
    ::close(fd_);
    fd_ = -1;
  }
}

bool TcpClient::connect(const Endpoint& to, double timeout_s)
{
  close();
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0)
  {
    last_error_ = errnoText("socket(TCP)");
    return false;
  }
  const sockaddr_in a = toSockaddr(to);
  int r = ::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
  if (r != 0 && errno != EINPROGRESS)
  {
    last_error_ = errnoText(("connect " + to.toString()).c_str());
    close();
    return false;
  }
  if (r != 0)
  {
    pollfd p{};
    p.fd = fd_;
    p.events = POLLOUT;
    r = ::poll(&p, 1, timeoutMs(timeout_s));
    int err = 0;
    socklen_t len = sizeof(err);
    if (r <= 0 || ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0 || err != 0)
    {
      errno = r == 0 ? ETIMEDOUT : (err != 0 ? err : errno);
      last_error_ = errnoText(("connect " + to.toString()).c_str());
      close();
      return false;
    }
  }
  // Back to blocking mode; reads go through poll() with a timeout.
  const int flags = ::fcntl(fd_, F_GETFL, 0);
  ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  return true;
}

bool TcpClient::sendAll(const uint8_t* data, size_t size)
{
  size_t sent = 0;
  while (fd_ >= 0 && sent < size)
  {
    const ssize_t n = ::send(fd_, data + sent, size - sent, MSG_NOSIGNAL);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      last_error_ = errnoText("send");
      return false;
    }
    sent += static_cast<size_t>(n);
  }
  return sent == size;
}

IoResult TcpClient::receive(uint8_t* buffer, size_t capacity, size_t& size, double timeout_s)
{
  if (fd_ < 0)
  {
    last_error_ = "not connected";
    return IoResult::kError;
  }
  const IoResult w = waitReadable(fd_, timeout_s, last_error_);
  if (w != IoResult::kData)
  {
    return w;
  }
  const ssize_t n = ::recv(fd_, buffer, capacity, MSG_DONTWAIT);
  if (n == 0)
  {
    return IoResult::kClosed;
  }
  if (n < 0)
  {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
    {
      return IoResult::kTimeout;
    }
    last_error_ = errnoText("recv");
    return IoResult::kError;
  }
  size = static_cast<size_t>(n);
  return IoResult::kData;
}

}  // namespace ardrone_protocol
