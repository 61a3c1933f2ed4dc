#include "served_robots.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "coulomb/gate/device_wire.h"
#include "coulomb/gate/udp_intranet.h"
#include "coulomb/stack/trace_wire.h"

namespace coulomb {
namespace {

using Clock = std::chrono::steady_clock;

// Datagrams of one kind read from one robot's socket per call (a cycle's are 1 to 4).
constexpr int kMaxPerDrain = 64;


}  // namespace

ServedRobots::ServedRobots(ServedRobotsConfig config) : config_(std::move(config)) {
  sender_.emplace(UdpSocket::bound({config_.address, 0}));
  for (int team = 0; team < 2; ++team) {
    openers_[static_cast<std::size_t>(team)].emplace(config_.keys[static_cast<std::size_t>(team)]);
    // As a base station started again is newer than anything its players took before.
    coach_sequence_[static_cast<std::size_t>(team)] = intranet_sequence_clock();
  }
  for (Robot& r : robots_) {
    r.motors.emplace(UdpSocket::bound({config_.address, 0}));
    r.telemetry.emplace(UdpSocket::bound({config_.address, 0}));
    // A port per robot: a report is taken only from the player whose socket it came to, so a
    // teammate (who holds the same key) cannot speak for it, as none can in the in-process match.
    r.reports.emplace(UdpSocket::bound({config_.address, 0}));
    r.devices = r.intranet = {config_.address, 0};
  }
}

std::string ServedRobots::robot_file(int robot, double period, const std::string& key_file,
                                     const std::string& checkpoint_file) const {
  const Robot& r = robots_[static_cast<std::size_t>(robot)];
  const int team = team_of(robot);
  char period_text[40];
  std::snprintf(period_text, sizeof period_text, "%.17g", period);  // the scene's, to the last bit
  std::string x;
  x += "<?xml version=\"1.0\"?>\n";
  x += config_.realtime ? "<!-- Written by coulomb serve --realtime: this robot on its own clock, its simulator on loopback. -->\n"
                        : "<!-- Written by coulomb serve: this robot stepped in lockstep by the simulator on loopback. -->\n";
  x += "<coulomb-robot format=\"1\">\n";
  x += "  <player number=\"" + std::to_string(robot % kPlayersPerTeam + 1) + "\" color=\"" +
       (team == 0 ? "Magenta" : "Cyan") + "\"/>\n";
  x += std::string("  <cycle period=\"") + period_text + "\"/>\n";
  if (!checkpoint_file.empty()) x += "  <checkpoint file=\"" + checkpoint_file + "\"/>\n";
  x += "  <telemetry address=\"" + endpoint_text({config_.address, r.telemetry->local_port()}) + "\"/>\n";
  x += "  <input channel=\"udp-devices\" listen=\"" + config_.address + ":0\"" +
       (config_.realtime ? "" : " clock=\"lockstep\"") + "/>\n";
  x += "  <input channel=\"udp-intranet\" listen=\"" + config_.address + ":0\" key=\"" + key_file + "\"/>\n";
  x += "  <output channel=\"udp-intranet\" peers=\"" +
       endpoint_text({config_.address, r.reports->local_port()}) + "\" key=\"" +
       key_file + "\"/>\n";
  x += "  <output channel=\"udp-motors\" local=\"" + config_.address + ":0\" motors=\"" +
       endpoint_text({config_.address, r.motors->local_port()}) + "\"/>\n";
  x += "</coulomb-robot>\n";
  return x;
}

std::vector<int> ServedRobots::wait_for_robots(double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    std::vector<int> missing;
    std::array<pollfd, kRobots> fds{};
    for (int r = 0; r < kRobots; ++r) {
      Robot& robot = robots_[static_cast<std::size_t>(r)];
      bool truncated = false;
      while (const auto n = robot.telemetry->receive(buffer_.data(), buffer_.size(), truncated)) {
        const auto d = truncated ? std::nullopt : decode_trace(buffer_.data(), *n);
        // A robot on its own clock (real time) already sends its traces: not refused, not used.
        if (d && d->kind == TraceKind::Trace && config_.realtime && d->player == r % kPlayersPerTeam + 1) continue;
        if (!d || d->kind != TraceKind::Hello || !take_hello(r, *d)) ++refused_;
      }
      if (!robot.heard) missing.push_back(r);
      fds[static_cast<std::size_t>(r)] = {robot.telemetry->native_handle(), POLLIN, 0};
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (missing.empty() || left <= 0.0) return missing;
    ::poll(fds.data(), fds.size(), static_cast<int>(left * 1000.0) + 1);
  }
}

bool ServedRobots::take_hello(int r, const DecodedTrace& hello) {
  if (hello.player != r % kPlayersPerTeam + 1 || hello.ports.intranet == 0) return false;  // not this robot's, or deaf
  Robot& robot = robots_[static_cast<std::size_t>(r)];
  robot.devices.port = hello.ports.devices;
  robot.intranet.port = hello.ports.intranet;
  robot.heard = true;
  return true;
}

// A robot not heard from yet has no port to send to: what it misses, it misses as a robot
// switched off does. Queued, and handed to the kernel with the rest of the cycle's
// (send_percepts); should it have no room, serve waits for room rather than drop a datagram:
// a robot's missing tick costs it the cycle.
void ServedRobots::send(const UdpEndpoint& to, const std::uint8_t* data, std::size_t size) {
  if (to.port == 0) return;
  batch_.add(to, data, size);
}

void ServedRobots::send_percepts(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts, bool tick) {
  // The intranet first, every robot's, then the devices: the intranet datagrams have the most
  // time to land in their sockets before a robot's tick starts its cycle.
  // A robot's are packed, as a station's own output packs them.
  for (int r = 0; r < kRobots; ++r) {
    const auto team = static_cast<std::size_t>(team_of(r));
    const UdpEndpoint& to = robots_[static_cast<std::size_t>(r)].intranet;
    auto queue = [&](const std::uint8_t* data, std::size_t size) { send(to, data, size); };
    packet_.clear();
    for (const RawDatagram& d : percepts[static_cast<std::size_t>(r)]->datagrams)
      packet_.add(openers_[team]->mac(), 0, ++coach_sequence_[team], d, queue);
    if (!packet_.empty()) queue(packet_.data(), packet_.size());
  }
  // A robot's device datagrams of the cycle in one packet, the tick last.
  for (int r = 0; r < kRobots; ++r) {
    const RawPercepts& p = *percepts[static_cast<std::size_t>(r)];
    Robot& robot = robots_[static_cast<std::size_t>(r)];
    auto pack = [&](const DeviceDatagram& d) {
      if (devices_.append(d.bytes.data(), d.size)) return;
      send(robot.devices, devices_.data(), devices_.size());
      devices_.clear();
      devices_.append(d.bytes.data(), d.size);
    };
    devices_.clear();
    EncoderFrame encoders;
    encoders.wheel_speeds = p.encoders.speeds;
    encoders.ball_in_handler = p.ball_in_handler;
    encoders.kicker_ready = p.kicker == KickerStatus::Ready;
    pack(encode_device(encoders, robot.encoder_sequence++, now));
    if (p.vision_fresh) {
      VisionFrame frame;
      frame.objects = p.vision;
      pack(encode_device(frame, robot.vision_sequence++, now));
    }
    if (tick) pack(encode_device(CycleTick{}, robot.tick_sequence++, now));
    send(robot.devices, devices_.data(), devices_.size());
  }
  unsent_ += batch_.flush(*sender_, config_.deadline);
}

void ServedRobots::exchange(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts,
                            std::array<RemoteCycle, kRobots>& out) {
  if (config_.realtime) {
    exchange_in_real_time(now, percepts, out);
    return;
  }
  send_percepts(now, percepts, true);

  for (RemoteCycle& c : out) {
    c.answered = false;
    c.commanded = false;
    c.command = ActuatorCommand{};
  }
  for (Robot& robot : robots_) robot.spoke = false;
  const auto deadline = Clock::now() + std::chrono::duration<double>(config_.deadline);
  // Only the telemetry sockets wake serve: a robot sends its trace (or a hello) last, after
  // its command and reports, so one wake-up a robot reads all three.
  std::array<pollfd, kRobots> fds{};
  std::array<int, kRobots> robot_of{};
  for (;;) {
    nfds_t n = 0;
    for (int r = 0; r < kRobots; ++r) {
      if (out[static_cast<std::size_t>(r)].answered || robots_[static_cast<std::size_t>(r)].absent) continue;
      fds[n] = {robots_[static_cast<std::size_t>(r)].telemetry->native_handle(), POLLIN, 0};
      robot_of[n++] = r;
    }
    if (n == 0) break;
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) {
      // What arrived counts, however late serve itself looks: a stall of this process (a
      // page fault, the host) must not lose a robot's answer that is waiting in its socket.
      for (int r = 0; r < kRobots; ++r)
        if (!out[static_cast<std::size_t>(r)].answered) drain_robot(r, now, out[static_cast<std::size_t>(r)]);
      break;
    }
    if (::poll(fds.data(), n, static_cast<int>(left * 1000.0) + 1) <= 0) continue;
    // Only the robots that sent something are read: ten robots answer one by one.
    for (nfds_t i = 0; i < n; ++i)
      if (fds[i].revents != 0) drain_robot(robot_of[i], now, out[static_cast<std::size_t>(robot_of[i])]);
  }
  for (int r = 0; r < kRobots; ++r) {
    RemoteCycle& c = out[static_cast<std::size_t>(r)];
    if (robots_[static_cast<std::size_t>(r)].absent) drain_robot(r, now, c);  // what it said meanwhile
    if (!c.answered) {
      ++lost_;
      // Silent through the whole cycle: not waited for until it speaks. One that spoke late (a
      // trace of an earlier cycle, a hello) is alive, and waited for again.
      robots_[static_cast<std::size_t>(r)].absent = !robots_[static_cast<std::size_t>(r)].spoke;
    } else {
      robots_[static_cast<std::size_t>(r)].absent = false;
    }
    drain_reports(r, c);
  }
}

// The motor command that datagram i of the last read is; what is not one is refused.
std::optional<DecodedDevice> ServedRobots::command_in(std::size_t i) {
  auto d = rx_.truncated(i) ? std::nullopt : decode_device(rx_.data(i), rx_.length(i));
  if (d && d->kind == DeviceKind::Actuators) return d;
  ++refused_;
  return std::nullopt;
}

// What each robot sent since the cycle before (its latest command and trace, on its own clock's
// stamps), then this cycle's percepts. A robot that sent nothing in a cycle's time has lost that
// cycle: its last command stands, without a kick, as in lockstep.
void ServedRobots::exchange_in_real_time(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts,
                                         std::array<RemoteCycle, kRobots>& out) {
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.period));
  if (!next_cycle_) {
    // The robots cycled while serve waited for the last of them: what they sent before the
    // match began is not this match's (their hellos still count).
    for (int r = 0; r < kRobots; ++r) discard_backlog(r);
    next_cycle_ = Clock::now();
  }
  const auto due = *next_cycle_;
  std::this_thread::sleep_until(due);
  // Half a period late or more: the match (physics, the referee, serve) could not keep up.
  if (Clock::now() >= due + period / 2) ++overruns_;
  // Late by more than a period, the next cycle follows at once and real time resumes from
  // there: no burst of cycles to catch up, which the robots could not follow.
  next_cycle_ = std::max(due + period, Clock::now());
  for (int r = 0; r < kRobots; ++r) {
    RemoteCycle& c = out[static_cast<std::size_t>(r)];
    Robot& robot = robots_[static_cast<std::size_t>(r)];
    c.answered = false;
    c.commanded = false;
    c.command = ActuatorCommand{};
    rx_.receive(*robot.motors, kMaxPerDrain);
    for (std::size_t i = 0; i < rx_.size(); ++i)
      if (const auto d = command_in(i)) {
        c.command = std::get<ActuatorCommand>(d->payload);  // the latest wins
        c.commanded = true;
      }
    bool fresh_trace = false;
    rx_.receive(*robot.telemetry, kMaxPerDrain);
    for (std::size_t i = 0; i < rx_.size(); ++i) {
      auto d = rx_.truncated(i) ? std::nullopt : decode_trace(rx_.data(i), rx_.length(i));
      if (!d || d->player != r % kPlayersPerTeam + 1 || (d->kind == TraceKind::Hello && !take_hello(r, *d))) {
        ++refused_;
        continue;
      }
      if (d->kind == TraceKind::Trace) {
        robot.last_trace = std::move(d->trace);
        fresh_trace = true;
      }
    }
    c.answered = c.commanded;
    c.trace = robot.last_trace;
    if (!fresh_trace) c.trace.faults.clear();  // a trace shown again: its faults were counted once
    if (!c.answered) {
      // The cycle is lost; the robot's reports stay in their socket for its next command's cycle.
      ++lost_;
      continue;
    }
    drain_reports(r, c);
  }
  send_percepts(now, percepts, false);
}

// Empties robot r's motor, telemetry and report sockets (a few seconds of a robot's datagrams
// at most: a flood does not hold the start up); hellos in them are taken.
void ServedRobots::discard_backlog(int r) {
  constexpr int kMaxBacklog = 4096;
  Robot& robot = robots_[static_cast<std::size_t>(r)];
  bool truncated = false;
  for (UdpSocket* socket : {&*robot.motors, &*robot.reports})
    for (int k = 0; k < kMaxBacklog && socket->receive(buffer_.data(), buffer_.size(), truncated); ++k) {
    }
  for (int k = 0; k < kMaxBacklog; ++k) {
    const auto n = robot.telemetry->receive(buffer_.data(), buffer_.size(), truncated);
    if (!n) break;
    const auto d = truncated ? std::nullopt : decode_trace(buffer_.data(), *n);
    if (d && d->kind == TraceKind::Hello && d->player == r % kPlayersPerTeam + 1) take_hello(r, *d);
  }
}

// The robot's motor command and trace of this cycle; an older one (a robot that answered after
// an earlier deadline) is dropped.
void ServedRobots::drain_robot(int r, Stamp now, RemoteCycle& out) {
  Robot& robot = robots_[static_cast<std::size_t>(r)];
  // Motors first: a robot sends its command inside its cycle and its trace after it. At most
  // kMaxPerDrain of each a call: a flood is read over the cycle's polls, never without end.
  rx_.receive(*robot.motors, kMaxPerDrain);
  for (std::size_t i = 0; i < rx_.size(); ++i) {
    const auto d = command_in(i);
    if (!d || d->stamp != now) continue;
    const auto intranet = out.command.intranet;
    out.command = std::get<ActuatorCommand>(d->payload);
    out.command.intranet = intranet;
    out.commanded = true;
  }
  rx_.receive(*robot.telemetry, kMaxPerDrain);
  for (std::size_t i = 0; i < rx_.size(); ++i) {
    auto d = rx_.truncated(i) ? std::nullopt : decode_trace(rx_.data(i), rx_.length(i));
    if (!d || d->player != r % kPlayersPerTeam + 1) {
      ++refused_;
      continue;
    }
    if (d->kind == TraceKind::Hello) {  // a robot started again, or whose gate moved a port: its next cycle goes there
      if (!take_hello(r, *d)) ++refused_;
      else robot.spoke = true;
      continue;
    }
    robot.spoke = true;  // alive, however late
    if (d->stamp != now) {  // a late trace, of a cycle whose deadline passed
      ++late_;
      continue;
    }
    out.trace = std::move(d->trace);
    out.answered = true;
  }
}

void ServedRobots::drain_reports(int r, RemoteCycle& out) {
  IntranetOpener& opener = *openers_[static_cast<std::size_t>(team_of(r))];
  rx_.receive(*robots_[static_cast<std::size_t>(r)].reports, kMaxPerDrain);
  for (std::size_t i = 0; i < rx_.size(); ++i) {
    if (rx_.truncated(i)) {
      ++refused_;
      continue;
    }
    opener.open_packet(rx_.data(i), rx_.length(i), [&](SealVerdict v, const RawDatagram& datagram, int sender) {
      if (v != SealVerdict::Accepted || intranet_sender(datagram) != sender || sender != r % kPlayersPerTeam + 1) {
        ++refused_;
        return;
      }
      // In real time two of a robot's cycles can fall in one of the match's: what does not fit
      // is not relayed, as a team radio drops what it has no slot for.
      if (!out.command.intranet.push_back(datagram)) ++(config_.realtime ? crowded_ : refused_);
    });
  }
}

}  // namespace coulomb
