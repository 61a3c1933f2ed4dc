#include "coulomb/gate/refbox_client.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <iterator>
#include <stdexcept>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace coulomb {
namespace {

constexpr std::size_t kReadChunk = 4096;
constexpr std::size_t kMaxReadPerPoll = 1u << 20;  // a flood is drained over several cycles
constexpr std::size_t kMaxHeld = 4096;             // commands held between two cycles

}  // namespace

RefboxClient::RefboxClient(Config config) : config_(std::move(config)) {
  sockaddr_in probe{};
  if (inet_pton(AF_INET, config_.box.address.c_str(), &probe.sin_addr) != 1)
    throw std::invalid_argument("referee box address '" + config_.box.address + "' is not an IPv4 dotted quad");
  if (config_.retry_min.micros <= 0 || config_.retry_max < config_.retry_min)
    throw std::invalid_argument("referee box retry times must be positive, the minimum no larger than the maximum");
  backoff_ = config_.retry_min;
}

RefboxClient::~RefboxClient() {
  if (fd_ >= 0) ::close(fd_);
}

void RefboxClient::drop(Stamp now) {
  if (fd_ >= 0) {
    ::close(fd_);
    if (established_) ++stats_.disconnects;
  }
  fd_ = -1;
  established_ = false;
  unsent_.clear();
  framer_.reset();
  next_attempt_ = now + backoff_;
  backoff_ = std::min(config_.retry_max, backoff_ + backoff_);
}

void RefboxClient::try_connect(Stamp now) {
  if (fd_ >= 0 || now < next_attempt_) return;
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return drop(now);
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // commands are tiny and urgent
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(config_.box.port);
  inet_pton(AF_INET, config_.box.address.c_str(), &to.sin_addr);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0 && errno != EINPROGRESS) return drop(now);
}

void RefboxClient::poll(Stamp now, std::vector<RefboxMessage>& out) {
  out.insert(out.end(), std::make_move_iterator(held_.begin()), std::make_move_iterator(held_.end()));
  held_.clear();
  read(now, out);
}

void RefboxClient::hold(Stamp now) { read(now, held_); }

bool RefboxClient::wait_for_messages(std::uint32_t count, Stamp now, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    hold(now);
    if (!connected()) return false;
    if (framed_ >= count) return true;
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) return false;
    pollfd p{fd_, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(left * 1000.0) + 1);
  }
}

std::uint16_t RefboxClient::local_port() const {
  if (!connected()) return 0;
  sockaddr_in local{};
  socklen_t length = sizeof local;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &length) != 0) return 0;
  return ntohs(local.sin_port);
}

void RefboxClient::read(Stamp now, std::vector<RefboxMessage>& out) {
  last_poll_ = now;
  try_connect(now);
  if (fd_ < 0) return;
  if (!established_) {
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, 0) <= 0) return;  // still connecting
    int error = 0;
    socklen_t length = sizeof error;
    if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &length) != 0 || error != 0) return drop(now);
    established_ = true;
    framed_ = 0;
    backoff_ = config_.retry_min;
    ++stats_.connects;
  }
  std::array<char, kReadChunk> chunk{};
  std::vector<std::string> texts;
  std::size_t read_total = 0;
  while (read_total < kMaxReadPerPoll) {
    const ssize_t n = ::recv(fd_, chunk.data(), chunk.size(), 0);
    if (n > 0) {
      framer_.feed(chunk.data(), static_cast<std::size_t>(n), texts);
      read_total += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n < 0 && errno == EINTR) continue;
    stats_.oversize += framer_.take_oversize();
    drop(now);  // the box closed the link, or it broke
    break;
  }
  stats_.oversize += framer_.take_oversize();
  framed_ += static_cast<std::uint32_t>(texts.size());
  for (const std::string& text : texts) {
    RefboxParseError error = RefboxParseError::None;
    if (std::optional<RefboxMessage> m = parse_refbox_message(text, error)) {
      ++stats_.messages;
      // Held for the next cycle at most kMaxHeld: a box that floods a station waiting for its
      // tick loses the excess (counted), and the station still frames what comes.
      if (&out == &held_ && held_.size() >= kMaxHeld) ++stats_.held_dropped;
      else out.push_back(std::move(*m));
    } else if (error == RefboxParseError::NotJson) {
      ++stats_.not_json;
    } else if (error == RefboxParseError::UnknownCommand) {
      ++stats_.unknown_commands;
    } else {
      ++stats_.bad_fields;
    }
  }
}

void RefboxClient::send_worldstate(const RefboxWorldState& w) {
  if (!connected()) {
    ++stats_.worldstates_dropped;
    return;
  }
  // A message the socket took only part of goes first, whole: the box frames by '\0'.
  const bool fresh = unsent_.empty();
  if (fresh) unsent_ = encode_worldstate(w);
  const ssize_t n = ::send(fd_, unsent_.data(), unsent_.size(), MSG_NOSIGNAL);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      ++stats_.worldstates_dropped;
      return drop(last_poll_);
    }
    if (fresh) unsent_.clear();  // nothing of it went: this one is simply not sent
    ++stats_.worldstates_dropped;
    return;
  }
  unsent_.erase(0, static_cast<std::size_t>(n));
  if (fresh) {
    ++stats_.worldstates_sent;
  } else {
    ++stats_.worldstates_dropped;  // this cycle's worldstate gave way to the last one's tail
  }
}

}  // namespace coulomb
