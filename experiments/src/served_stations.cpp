#include "served_stations.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "coulomb/gate/udp_intranet.h"

namespace coulomb {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kMaxPerDrain = 64;  // datagrams read from one socket per call (a cycle's are a few)
// A station's coach datagrams in one cycle, at most (it sends about ten): more is a flood, refused.
constexpr std::size_t kMaxStationDatagrams = 64;

}  // namespace

ServedStations::ServedStations(ServedStationsConfig config)
    : config_(std::move(config)), box_(UdpEndpoint{config_.address, 0}) {
  sender_.emplace(UdpSocket::bound({config_.address, 0}));
  for (int team = 0; team < 2; ++team) {
    const auto t = static_cast<std::size_t>(team);
    openers_[t].emplace(config_.keys[t]);
    // As a player started again is newer than anything its station took before.
    for (std::uint64_t& s : report_sequence_[t]) s = intranet_sequence_clock();
    stations_[t].clock.emplace(UdpSocket::bound({config_.address, 0}));
    stations_[t].datagrams.emplace(UdpSocket::bound({config_.address, 0}));
  }
}

std::string ServedStations::station_file(int team, const std::string& team_name, double period,
                                         const std::string& key_file) const {
  const Station& s = stations_[static_cast<std::size_t>(team)];
  char period_text[40], wait_text[40];
  std::snprintf(period_text, sizeof period_text, "%.17g", period);
  // Well inside serve's deadline: a box message late by that much costs the cycle anyway.
  std::snprintf(wait_text, sizeof wait_text, "%.17g", std::clamp(config_.deadline / 2.0, 0.001, 60.0));
  // A team name is the team file's own text: printable ASCII that an XML attribute holds
  // plainly, 1..64 characters as a base-station file takes it (the worldstate's teamName only).
  std::string name;
  for (char c : team_name.substr(0, 64)) {
    const bool plain = c >= 0x20 && c < 0x7f && c != '"' && c != '<' && c != '>' && c != '&';
    name += plain ? c : '_';
  }
  if (name.empty()) name = team == 0 ? "magenta" : "cyan";
  std::string x;
  x += "<?xml version=\"1.0\"?>\n";
  x += config_.realtime ? "<!-- Written by coulomb serve --realtime: this base station on its own clock, serve its referee box and intranet. -->\n"
                        : "<!-- Written by coulomb serve: this base station stepped in lockstep, serve its referee box and intranet. -->\n";
  x += "<coulomb-coach format=\"1\">\n";
  x += "  <team name=\"" + name + "\" address=\"" + config_.team_addresses[static_cast<std::size_t>(team)] +
       "\" color=\"" + (team == 0 ? "Magenta" : "Cyan") + "\"/>\n";
  x += std::string("  <cycle period=\"") + period_text + "\"/>\n";
  x += "  <refbox address=\"" + endpoint_text({config_.address, box_.port()}) + "\" retry_max=\"0.5\"/>\n";
  x += "  <simulator address=\"" + endpoint_text({config_.address, s.clock->local_port()}) + "\" listen=\"" +
       config_.address + ":0\" clock=\"" + (config_.realtime ? "wall" : "lockstep") + "\" referee_wait=\"" +
       wait_text + "\"/>\n";
  x += "  <input channel=\"udp-intranet\" listen=\"" + config_.address + ":0\" key=\"" + key_file + "\"/>\n";
  x += "  <output channel=\"udp-intranet\" peers=\"" + endpoint_text({config_.address, s.datagrams->local_port()}) +
       "\" key=\"" + key_file + "\"/>\n";
  x += "</coulomb-coach>\n";
  return x;
}

// A hello (the station's ports) or a done of cycle `now` on team t's clock socket; `done` set
// by this cycle's. What is neither is refused.
void ServedStations::take_clock(int team, bool& done, Stamp now) {
  Station& s = stations_[static_cast<std::size_t>(team)];
  rx_.receive(*s.clock, kMaxPerDrain);
  for (std::size_t i = 0; i < rx_.size(); ++i) {
    const auto m = rx_.truncated(i) ? std::nullopt : decode_station_clock(rx_.data(i), rx_.length(i));
    if (!m || m->kind == StationClockKind::Tick) {
      ++refused_;
      continue;
    }
    s.spoke = true;
    if (m->kind == StationClockKind::Hello) {
      s.clock_port = m->clock_port;
      s.intranet_port = m->intranet_port;
      s.refbox_port = m->refbox_port;
      s.heard = true;
    } else if (m->stamp == now) {
      done = true;
      s.tick_expected = m->datagrams;
    }  // a done of an earlier cycle, after its deadline: nothing to take from it
  }
}

void ServedStations::drain_datagrams(int team, StationCycle& out) {
  rx_.receive(*stations_[static_cast<std::size_t>(team)].datagrams, kMaxPerDrain);
  for (std::size_t i = 0; i < rx_.size(); ++i) {
    if (rx_.truncated(i)) {
      ++refused_;
      continue;
    }
    openers_[static_cast<std::size_t>(team)]->open_packet(
        rx_.data(i), rx_.length(i), [&](SealVerdict v, const RawDatagram& datagram, int sender) {
          if (v != SealVerdict::Accepted || sender != 0 || intranet_sender(datagram) != 0 ||
              out.sent.size() >= kMaxStationDatagrams) {
            ++refused_;
            return;
          }
          out.sent.push_back(datagram);
        });
  }
}

// What a station whose last cycle was lost sent after its deadline: not this cycle's.
void ServedStations::discard_late(int team) {
  Station& s = stations_[static_cast<std::size_t>(team)];
  if (!s.behind) return;
  s.behind = false;
  for (int k = 0; k < 16 && rx_.receive(*s.datagrams, kMaxPerDrain) > 0; ++k)
    for (std::size_t i = 0; i < rx_.size(); ++i) {  // records, as the cycle counts them
      auto records = sealed_records(rx_.data(i), rx_.length(i));
      const std::uint8_t* record = nullptr;
      std::size_t n = 0;
      while (records.next(record, n)) ++late_;
    }
}

// Queued, and handed to the kernel with the rest of the cycle's at the end of begin().
void ServedStations::send(std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  if (port == 0) return;  // not heard from yet: it misses this, as a station switched off would
  batch_.add({config_.address, port}, data, size);
}

std::vector<int> ServedStations::wait_for_stations(double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    box_.service();
    std::vector<int> missing;
    for (int team = 0; team < 2; ++team) {
      bool done = false;
      take_clock(team, done, Stamp{-1});
      const Station& s = stations_[static_cast<std::size_t>(team)];
      // Up: it said where it listens, from a link the box holds.
      if (!s.heard || s.refbox_port == 0 || !box_.written_to(s.refbox_port)) missing.push_back(team);
    }
    if (missing.empty() || Clock::now() >= deadline) return missing;
    std::array<pollfd, 2> fds{{{stations_[0].clock->native_handle(), POLLIN, 0}, {stations_[1].clock->native_handle(), POLLIN, 0}}};
    ::poll(fds.data(), fds.size(), 20);  // the box's listener is looked at between the polls
  }
}

void ServedStations::begin(Stamp now, const std::array<std::vector<RawDatagram>, 2>& reports,
                           const RefereeCommands& issued) {
  cycle_ = now;
  box_.service();
  // The box's commands (TCP) and the players' reports, each under its sender's name as the
  // players seal them, then the ticks: the reports and ticks leave in one call, reports first,
  // and a tick counts the box messages its station is to wait for.
  for (int team = 0; team < 2; ++team) {
    const auto t = static_cast<std::size_t>(team);
    auto queue = [&](const std::uint8_t* data, std::size_t size) { send(stations_[t].intranet_port, data, size); };
    packet_.clear();
    for (const RawDatagram& d : reports[t]) {
      const int sender = intranet_sender(d);
      if (sender < 1 || sender > 5) continue;  // the match carries only its players' reports
      packet_.add(openers_[t]->mac(), sender, ++report_sequence_[t][static_cast<std::size_t>(sender)], d, queue);
    }
    if (!packet_.empty()) queue(packet_.data(), packet_.size());
  }
  for (RefereeCommand c : issued)
    if (const auto m = to_refbox_message(c, config_.team_addresses[0], config_.team_addresses[1])) {
      box_.broadcast(*m, config_.deadline);
      ++box_commands_;
    }
  if (config_.realtime) {  // no tick: the stations keep their own clocks
    unsent_ += batch_.flush(*sender_, config_.deadline);
    return;
  }
  for (int team = 0; team < 2; ++team) {
    discard_late(team);
    Station& s = stations_[static_cast<std::size_t>(team)];
    s.spoke = false;
    s.tick_expected = 0;
    StationClockMessage tick;
    tick.kind = StationClockKind::Tick;
    tick.stamp = now;
    tick.box_messages = box_.written_to(s.refbox_port).value_or(0);
    const StationClockDatagram d = encode_station_clock(tick);
    send(s.clock_port, d.bytes.data(), d.size);
  }
  // The reports ahead of the ticks, in one call: a station's tick comes after its reports.
  unsent_ += batch_.flush(*sender_, config_.deadline);
}

void ServedStations::finish(std::array<StationCycle, 2>& out) {
  const Stamp now = cycle_;
  for (StationCycle& c : out) {
    c.answered = false;
    c.sent.clear();
  }
  if (config_.realtime) {
    // What each station sent since the cycle before; its hellos keep its ports current.
    for (int team = 0; team < 2; ++team) {
      bool done = false;
      take_clock(team, done, now);
      drain_datagrams(team, out[static_cast<std::size_t>(team)]);
      out[static_cast<std::size_t>(team)].answered = true;
    }
    return;
  }
  std::array<bool, 2> done{};
  const auto deadline = Clock::now() + std::chrono::duration<double>(config_.deadline);
  for (;;) {
    std::array<pollfd, 4> fds{};
    nfds_t n = 0;
    for (int team = 0; team < 2; ++team) {
      const auto t = static_cast<std::size_t>(team);
      const bool complete = done[t] && out[t].sent.size() >= stations_[t].tick_expected;
      if (complete || stations_[t].absent) continue;
      fds[n++] = {stations_[t].clock->native_handle(), POLLIN, 0};
      fds[n++] = {stations_[t].datagrams->native_handle(), POLLIN, 0};
    }
    if (n == 0) break;
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left > 0.0) ::poll(fds.data(), n, static_cast<int>(left * 1000.0) + 1);
    // Both stations are read after every wake: what arrived counts, however late serve looks.
    for (int team = 0; team < 2; ++team) {
      const auto t = static_cast<std::size_t>(team);
      take_clock(team, done[t], now);
      drain_datagrams(team, out[t]);
    }
    if (left <= 0.0) break;
  }
  for (int team = 0; team < 2; ++team) {
    const auto t = static_cast<std::size_t>(team);
    Station& s = stations_[t];
    if (s.absent) {  // not waited for: what it said meanwhile
      take_clock(team, done[t], now);
      drain_datagrams(team, out[t]);
    }
    out[t].answered = done[t] && out[t].sent.size() >= s.tick_expected;
    if (!out[t].answered) {
      ++lost_;
      // A lost cycle's datagrams are lost with it, and what comes of it later is discarded
      // before the next tick: a station's datagrams never count for another cycle.
      late_ += out[t].sent.size();
      out[t].sent.clear();
      s.behind = true;
      // Silent through the whole cycle: not waited for until it speaks (a done, a hello).
      s.absent = !s.spoke;
    } else {
      s.absent = false;
    }
  }
}

}  // namespace coulomb
