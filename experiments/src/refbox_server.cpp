#include "refbox_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace coulomb {
namespace {

constexpr std::size_t kMaxReadPerService = 1u << 20;  // a flooding station is read over several cycles

}  // namespace

RefboxServer::RefboxServer(const UdpEndpoint& listen) {
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(listen.port);
  if (inet_pton(AF_INET, listen.address.c_str(), &at.sin_addr) != 1)
    throw std::invalid_argument("referee box address '" + listen.address + "' is not an IPv4 dotted quad");
  listener_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listener_ < 0) throw std::runtime_error(std::string("referee box: no socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(listener_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0 || ::listen(listener_, 8) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listener_);
    throw std::runtime_error("referee box: cannot listen on " + endpoint_text(listen) + ": " + why);
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(listener_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
}

RefboxServer::~RefboxServer() {
  for (Link& l : links_) ::close(l.fd);
  ::close(listener_);
}

void RefboxServer::close_link(std::size_t i) {
  ::close(links_[i].fd);
  links_.erase(links_.begin() + static_cast<std::ptrdiff_t>(i));
  ++stats_.dropped;
}

void RefboxServer::service() {
  for (;;) {
    sockaddr_in peer{};
    socklen_t length = sizeof peer;
    const int fd = ::accept4(listener_, reinterpret_cast<sockaddr*>(&peer), &length, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;
    if (links_.size() >= kMaxLinks) {
      ::close(fd);
      ++stats_.turned_away;
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // commands are tiny and urgent
    Link link;
    link.fd = fd;
    link.peer_port = ntohs(peer.sin_port);
    links_.push_back(std::move(link));
    ++stats_.links;
  }
  std::array<char, 4096> chunk{};
  for (std::size_t i = 0; i < links_.size();) {
    Link& link = links_[i];
    std::vector<std::string> texts;
    bool ended = false;
    for (std::size_t total = 0; total < kMaxReadPerService;) {
      const ssize_t n = ::recv(link.fd, chunk.data(), chunk.size(), 0);
      if (n > 0) {
        link.framer.feed(chunk.data(), static_cast<std::size_t>(n), texts);
        total += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      ended = !(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK));
      break;
    }
    stats_.refused += link.framer.take_oversize();
    for (const std::string& text : texts) {
      const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
      const bool worldstate = j.is_object() && j.contains("type") && j["type"] == "worldstate" && j.contains("robots") &&
                              j["robots"].is_array() && j.contains("balls") && j["balls"].is_array();
      ++(worldstate ? stats_.worldstates : stats_.refused);
    }
    if (ended) close_link(i);
    else ++i;
  }
}

bool RefboxServer::write_all(Link& link, const std::string& text, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::send(link.fd, text.data() + done, text.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) return false;
    pollfd p{link.fd, POLLOUT, 0};
    ::poll(&p, 1, static_cast<int>(left * 1000.0) + 1);
  }
  return true;
}

void RefboxServer::broadcast(const RefboxMessage& m, double seconds) {
  const std::string text = encode_refbox_message(m);
  for (std::size_t i = 0; i < links_.size();) {
    // A link cut inside a message would leave its station a torn one: the link goes instead.
    if (!write_all(links_[i], text, seconds)) {
      close_link(i);
      continue;
    }
    ++links_[i].written;
    ++i;
  }
}

std::optional<std::uint32_t> RefboxServer::written_to(std::uint16_t peer_port) const {
  for (const Link& l : links_)
    if (l.peer_port == peer_port) return l.written;
  return std::nullopt;
}

}  // namespace coulomb
