#include "coulomb/gate/udp_channels.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <sys/uio.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <variant>

namespace coulomb {
namespace {

sockaddr_in to_sockaddr(const UdpEndpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  if (inet_pton(AF_INET, e.address.c_str(), &a.sin_addr) != 1)
    throw std::invalid_argument("not an IPv4 address: '" + e.address + "'");
  return a;
}

std::runtime_error socket_error(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

FaultReport device_fault(Stamp now, Channel channel, FaultKind kind, double value) {
  FaultReport f;
  f.stamp = now;
  f.reporter = LayerId::Gate;
  f.channel = channel;
  f.kind = kind;
  f.value = value;
  return f;
}

}  // namespace

std::string endpoint_text(const UdpEndpoint& e) { return e.address + ":" + std::to_string(e.port); }

UdpEndpoint parse_endpoint(const std::string& text) {
  const auto colon = text.rfind(':');
  const auto bad = [&] { return std::invalid_argument("not an address:port: '" + text + "'"); };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size() || text.size() - colon - 1 > 5) throw bad();
  UdpEndpoint e;
  e.address = text.substr(0, colon);
  unsigned long port = 0;
  for (std::size_t i = colon + 1; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') throw bad();
    port = port * 10 + static_cast<unsigned long>(text[i] - '0');
  }
  if (port > 65535) throw bad();
  e.port = static_cast<std::uint16_t>(port);
  in_addr probe{};
  if (inet_pton(AF_INET, e.address.c_str(), &probe) != 1) throw bad();
  return e;
}

UdpSocket UdpSocket::bound(const UdpEndpoint& local) {
  const sockaddr_in a = to_sockaddr(local);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw socket_error("udp socket");
  UdpSocket s(fd);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    throw socket_error("cannot bind udp " + endpoint_text(local));
  sockaddr_in bound{};
  socklen_t n = sizeof bound;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &n) != 0) throw socket_error("getsockname");
  s.port_ = ntohs(bound.sin_port);
  return s;
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_), port_(other.port_) { other.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    port_ = other.port_;
    other.fd_ = -1;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}


void UdpSocket::allow_broadcast() {
  const int on = 1;
  if (::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on) != 0) throw socket_error("udp SO_BROADCAST");
}

std::optional<std::size_t> UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity, bool& truncated) {
  // MSG_TRUNC: the datagram's real length comes back even when it did not fit.
  const ssize_t n = ::recv(fd_, buffer, capacity, MSG_TRUNC);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return std::nullopt;
    if (errno == ECONNREFUSED) return std::nullopt;  // an earlier send's ICMP: nothing to read
    throw socket_error("udp receive");
  }
  truncated = static_cast<std::size_t>(n) > capacity;
  return truncated ? capacity : static_cast<std::size_t>(n);
}

UdpReceiveBatch::UdpReceiveBatch() : bytes_(kMaxDatagrams * kMaxDatagramBytes) {}

std::size_t UdpReceiveBatch::receive(UdpSocket& socket, std::size_t max) {
  count_ = 0;
  max = std::min(max, kMaxDatagrams);
  if (max == 0) return 0;
  std::array<mmsghdr, kMaxDatagrams> messages{};
  std::array<iovec, kMaxDatagrams> pieces{};
  for (std::size_t i = 0; i < max; ++i) {
    pieces[i] = {bytes_.data() + i * kMaxDatagramBytes, kMaxDatagramBytes};
    messages[i].msg_hdr.msg_iov = &pieces[i];
    messages[i].msg_hdr.msg_iovlen = 1;
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int n = ::recvmmsg(socket.native_handle(), messages.data(), static_cast<unsigned>(max), MSG_DONTWAIT, nullptr);
    if (n >= 0) {
      count_ = static_cast<std::size_t>(n);
      for (std::size_t i = 0; i < count_; ++i) {
        truncated_[i] = (messages[i].msg_hdr.msg_flags & MSG_TRUNC) != 0;
        lengths_[i] = std::min<std::size_t>(messages[i].msg_len, kMaxDatagramBytes);
      }
      return count_;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
    // An earlier send's ICMP, or a signal: reported once, the next read is the datagrams'.
    if (errno != ECONNREFUSED && errno != EINTR) throw socket_error("udp receive");
  }
  return 0;
}

bool UdpSocket::wait_readable(double seconds) {
  pollfd p{fd_, POLLIN, 0};
  const int ms = seconds <= 0.0 ? 0 : static_cast<int>(std::min(seconds, 3600.0) * 1000.0) + 1;
  const int n = ::poll(&p, 1, ms);
  if (n < 0 && errno != EINTR) throw socket_error("udp poll");
  return n > 0;
}

void UdpSendBatch::add(const UdpEndpoint& to, const std::uint8_t* data, std::size_t size) {
  if (size > kMaxDatagramBytes) throw std::invalid_argument("a datagram of " + std::to_string(size) + " bytes is too long to batch");
  const sockaddr_in a = to_sockaddr(to);
  targets_.push_back({a.sin_addr.s_addr, a.sin_port, bytes_.size(), size});
  bytes_.insert(bytes_.end(), data, data + size);
}

void UdpSendBatch::reserve(std::size_t datagrams, std::size_t bytes) {
  targets_.reserve(datagrams);
  bytes_.reserve(bytes);
}

int UdpSendBatch::send_some(UdpSocket& socket, std::size_t from, std::size_t n) {
  // At most this many a call: the kernel's own limit is UIO_MAXIOV (1024).
  constexpr std::size_t kChunk = 64;
  std::array<mmsghdr, kChunk> messages{};
  std::array<iovec, kChunk> pieces{};
  std::array<sockaddr_in, kChunk> addresses{};
  n = std::min(n, kChunk);
  for (std::size_t i = 0; i < n; ++i) {
    const Target& t = targets_[from + i];
    addresses[i].sin_family = AF_INET;
    addresses[i].sin_port = t.port;
    addresses[i].sin_addr.s_addr = t.address;
    pieces[i] = {bytes_.data() + t.offset, t.size};
    messages[i].msg_hdr.msg_name = &addresses[i];
    messages[i].msg_hdr.msg_namelen = sizeof addresses[i];
    messages[i].msg_hdr.msg_iov = &pieces[i];
    messages[i].msg_hdr.msg_iovlen = 1;
  }
  return ::sendmmsg(socket.native_handle(), messages.data(), static_cast<unsigned>(n), 0);
}

std::size_t UdpSendBatch::flush_now(UdpSocket& socket) {
  std::size_t sent = 0, dropped = 0;
  int refused_in_a_row = 0;
  while (sent < targets_.size()) {
    const int done = send_some(socket, sent, targets_.size() - sent);
    if (done > 0) {
      sent += static_cast<std::size_t>(done);
      refused_in_a_row = 0;
      continue;
    }
    if (errno == EINTR) continue;
    // An earlier datagram's ICMP is reported once, on this call: the datagram itself goes again.
    if (errno == ECONNREFUSED && ++refused_in_a_row < 2) continue;
    ++dropped;  // no room now, or refused: this one is lost, the others still go
    ++sent;
    refused_in_a_row = 0;
  }
  targets_.clear();
  bytes_.clear();
  return dropped;
}

std::size_t UdpSendBatch::flush(UdpSocket& socket, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::size_t sent = 0;
  while (sent < targets_.size()) {
    const int done = send_some(socket, sent, targets_.size() - sent);
    if (done > 0) {
      sent += static_cast<std::size_t>(done);
      continue;
    }
    if (errno == ECONNREFUSED || errno == EINTR) continue;  // an earlier datagram's ICMP; a signal
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      targets_.clear();
      bytes_.clear();
      throw socket_error("udp send");
    }
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) break;
    pollfd p{socket.native_handle(), POLLOUT, 0};
    ::poll(&p, 1, static_cast<int>(std::min(left, 1.0) * 1000.0) + 1);
  }
  const std::size_t unsent = targets_.size() - sent;
  targets_.clear();
  bytes_.clear();
  return unsent;
}

void UdpSocket::send_to(const UdpEndpoint& to, const std::uint8_t* data, std::size_t size) {
  const sockaddr_in a = to_sockaddr(to);
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != ECONNREFUSED) throw socket_error("udp send");
}

UdpDeviceInput::UdpDeviceInput(Config config) : config_(std::move(config)) {
  to_sockaddr(config_.listen);  // a bad address is a config error now, not at the first cycle
}

UdpSocket rebind(const UdpEndpoint& configured, std::optional<UdpSocket>& socket) {
  // A port the kernel picked (0 in the robot file) is kept across restarts: its devices, or
  // the simulator stepping it, still send there.
  UdpEndpoint at = configured;
  if (at.port == 0 && socket) at.port = socket->local_port();
  socket.reset();
  try {
    return UdpSocket::bound(at);
  } catch (const std::runtime_error&) {
    if (at.port == configured.port) throw;
    return UdpSocket::bound(configured);  // taken meanwhile: a new one (a lockstep robot says where)
  }
}

void UdpDeviceInput::open() {
  // A restarted gate rebinds: the old socket's queue may hold what broke it.
  socket_.emplace(rebind(config_.listen, socket_));
  vision_ = Stream{};
  encoders_ = Stream{};
  held_.clear();
  held_dropped_ = 0;
  after_tick_ = 0;
}

std::uint16_t UdpDeviceInput::local_port() const {
  if (!socket_) throw std::logic_error("udp-devices: not open");
  return socket_->local_port();
}

void UdpDeviceInput::read(Stamp now, RawPercepts& into, FaultReports& faults) {
  if (!socket_) open();
  if (config_.lockstep) {
    // The cycle is the tick's: what came before it, and nothing after (the next cycle's).
    for (const Held& h : held_) {
      if (h.truncated) faults.push_back(device_fault(now, Channel::Vision, FaultKind::CorruptDatagram, static_cast<double>(h.datagram.size)));
      else take(now, h.datagram.bytes.data(), h.datagram.size, into, faults);
    }
    if (held_dropped_ > 0)
      faults.push_back(device_fault(now, Channel::Vision, FaultKind::Overflow, static_cast<double>(held_dropped_)));
    if (after_tick_ > 0)
      faults.push_back(device_fault(now, Channel::Vision, FaultKind::CorruptDatagram, static_cast<double>(after_tick_)));
    held_.clear();
    held_dropped_ = 0;
    after_tick_ = 0;
    return;
  }
  // The budget counts datagrams, not packets: a packet may hold dozens.
  for (int left = config_.max_datagrams_per_read; left > 0;) {
    bool truncated = false;
    const std::optional<std::size_t> n = socket_->receive(buffer_.data(), buffer_.size(), truncated);
    if (!n) break;
    take_or_refuse(now, buffer_.data(), *n, truncated, left, into, faults);
  }
}

std::optional<Stamp> UdpDeviceInput::wait_for_cycle(double seconds) {
  if (!config_.lockstep) return std::nullopt;
  if (!socket_) open();
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  // Waited for first, read after: a robot is done with its cycle before the next arrives, so
  // a read first would mostly find nothing (a system call a cycle for nothing).
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (!socket_->wait_readable(std::max(left, 0.0))) return std::nullopt;
    bool truncated = false;
    const std::optional<std::size_t> n = socket_->receive(buffer_.data(), buffer_.size(), truncated);
    if (n) {
      // Held before the deadline is looked at: a datagram read as the wait ran out is the
      // next cycle's all the same (dropping it cost served robots their encoder reading
      // whenever the simulator was slower than the caller's wait).
      if (truncated) {
        hold(buffer_.data(), *n, true);
      } else {
        auto records = device_records(buffer_.data(), *n);
        const std::uint8_t* record = nullptr;
        std::size_t size = 0;
        while (records.next(record, size)) {
          // Only what says it is a tick is decoded now: the rest is decoded once, by read().
          const bool says_tick = size > 6 && record[6] == static_cast<std::uint8_t>(DeviceKind::CycleTick);
          const std::optional<DecodedDevice> d = says_tick ? decode_device(record, size) : std::nullopt;
          if (!d || d->kind != DeviceKind::CycleTick) {
            hold(record, size, false);
            continue;
          }
          while (records.next(record, size)) ++after_tick_;
          return d->stamp;
        }
      }
      // A flood without a tick ends the wait on time, as silence does.
      if (Clock::now() >= deadline) return std::nullopt;
    }
  }
}

void UdpDeviceInput::hold(const std::uint8_t* data, std::size_t size, bool truncated) {
  if (held_.size() >= static_cast<std::size_t>(config_.max_datagrams_per_read)) {
    ++held_dropped_;  // a flood between two ticks: reported with the cycle
    return;
  }
  Held h;
  // Longer than any datagram: a defect, whatever its first bytes say.
  h.truncated = truncated || size > h.datagram.bytes.size();
  h.datagram.size = static_cast<std::uint16_t>(std::min(size, h.datagram.bytes.size()));
  std::copy_n(data, h.datagram.size, h.datagram.bytes.begin());
  held_.push_back(h);
}

// A packet's datagrams, each taken or refused on its own while the cycle's budget lasts (a
// datagram, or an empty or cut packet, costs one); what is over budget is one Overflow.
void UdpDeviceInput::take_or_refuse(Stamp now, const std::uint8_t* data, std::size_t size, bool truncated, int& left,
                                    RawPercepts& into, FaultReports& faults) {
  if (truncated || size == 0) {
    --left;
    faults.push_back(device_fault(now, Channel::Vision, FaultKind::CorruptDatagram, static_cast<double>(size)));
    return;
  }
  auto records = device_records(data, size);
  const std::uint8_t* record = nullptr;
  std::size_t n = 0;
  while (records.next(record, n)) {
    if (left <= 0) {
      faults.push_back(device_fault(now, Channel::Vision, FaultKind::Overflow, static_cast<double>(n)));
      return;
    }
    --left;
    take(now, record, n, into, faults);
  }
}

void UdpDeviceInput::take(Stamp now, const std::uint8_t* data, std::size_t size, RawPercepts& into,
                          FaultReports& faults) {
  const std::optional<DecodedDevice> d = decode_device(data, size);
  if (d && d->kind == DeviceKind::CycleTick) return;  // a clock's, read by wait_for_cycle
  if (!d || d->kind == DeviceKind::Actuators) {  // the camera's port takes no motor commands
    faults.push_back(device_fault(now, Channel::Vision, FaultKind::CorruptDatagram, static_cast<double>(size)));
    return;
  }
  const Channel channel = d->kind == DeviceKind::Vision ? Channel::Vision : Channel::Encoders;
  Stream& stream = d->kind == DeviceKind::Vision ? vision_ : encoders_;
  if (stream.sequence.check(d->sequence) != SequenceGuard::Verdict::Accepted) {
    faults.push_back(device_fault(now, channel, FaultKind::OutOfSequence, static_cast<double>(d->sequence)));
    return;
  }
  // Both stamps are bounded (kMaxWireStamp, the robot's own clock): no overflow.
  const std::int64_t delay = std::clamp(now.micros, -kMaxWireStamp, kMaxWireStamp) - d->stamp.micros;
  if (!stream.fastest || delay < *stream.fastest) stream.fastest = delay;
  if (delay - *stream.fastest > config_.max_age.micros) {
    faults.push_back(device_fault(now, channel, FaultKind::OutOfSequence, 1e-6 * static_cast<double>(delay - *stream.fastest)));
    return;
  }
  // A newer frame of the same kind in the same cycle replaces the one before.
  if (const auto* vision = std::get_if<VisionFrame>(&d->payload)) {
    into.vision = vision->objects;
    into.vision_fresh = true;
  } else if (const auto* encoders = std::get_if<EncoderFrame>(&d->payload)) {
    into.encoders.fresh = true;
    into.encoders.speeds = encoders->wheel_speeds;
    into.ball_in_handler = encoders->ball_in_handler;
    into.kicker = encoders->kicker_ready ? KickerStatus::Ready : KickerStatus::Pending;
  }
}

UdpActuatorOutput::UdpActuatorOutput(Config config) : config_(std::move(config)) {
  to_sockaddr(config_.local);
  to_sockaddr(config_.motors);
}

void UdpActuatorOutput::open() {
  socket_.reset();
  socket_.emplace(UdpSocket::bound(config_.local));
}

void UdpActuatorOutput::write(const ActuatorCommand& command) {
  if (!socket_) open();
  const DeviceDatagram d = encode_device(command, sequence_++, command.stamp);
  socket_->send_to(config_.motors, d.bytes.data(), d.size);
}

}  // namespace coulomb
