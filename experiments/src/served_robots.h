#pragma once
// coulomb serve's side of the wire: the match's ten robots as coulomb-robot processes on
// loopback, stepped in lockstep (or, with ServedRobotsConfig::realtime, on their own clocks). Each cycle every robot gets, over exactly the channels a
// real robot has (configs/README.md, "Device datagrams", "Team intranet"), the coach's
// datagrams the match delivers to it (sealed with its team's key), its encoder reading and
// camera frame, then the cycle's tick; the cycle ends when every robot's trace for it has come
// back, or at the deadline (that robot's command is lost). What the robots tell their team is
// opened with the team key and handed to the match, which carries it over its seeded intranet.
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/env/remote_robots.h"
#include "coulomb/gate/device_wire.h"
#include "coulomb/gate/intranet_seal.h"
#include "coulomb/gate/udp_channels.h"
#include "coulomb/stack/trace_wire.h"

namespace coulomb {

struct ServedRobotsConfig {
  std::string address{"127.0.0.1"};  // every socket's, serve's and the robots'
  double deadline{2.0};               // s a cycle waits for a robot's trace
  std::array<IntranetKey, 2> keys;    // Magenta's, Cyan's
  // Real time (1x): the robots keep their own wall clocks; a cycle starts every `period` s of
  // wall time, takes the last command and trace each robot sent since the cycle before, and
  // sends the new percepts. No tick, no waiting: the robots' own timing, for rehearsal.
  bool realtime{false};
  double period{1.0 / 30.0};
};

class ServedRobots : public RemoteRobots {
 public:
  // Binds serve's sockets. The robots bind their own ports (any free one) and say which in
  // their hello, so no port is promised to a robot that another process could take first.
  explicit ServedRobots(ServedRobotsConfig config);

  // robot.xml of robot r (0..4 Magenta, 5..9 Cyan) in lockstep with this server; `key_file`
  // and `checkpoint_file` (empty: none) as the file should name them. The checkpoint interval
  // stays the default (1 s), the in-process stacks' too: a layer restart restores the same state.
  std::string robot_file(int robot, double period, const std::string& key_file, const std::string& checkpoint_file) const;

  // Waits until every robot has said it is up, at most `seconds`; the robots not heard from.
  std::vector<int> wait_for_robots(double seconds);

  void exchange(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts,
                std::array<RemoteCycle, kRobots>& out) override;

  std::uint64_t refused() const { return refused_; }  // datagrams that were not what they should be
  std::uint64_t lost() const { return lost_; }        // robot-cycles without a trace by the deadline
  std::uint64_t unsent() const { return unsent_; }    // datagrams the kernel had no room for within the deadline
  std::uint64_t late() const { return late_; }        // traces that came after their cycle's deadline
  // Real time: cycles that started half a period or more after their wall time (the match overran).
  std::uint64_t overruns() const { return overruns_; }
  // Real time: team reports that did not fit a cycle's room (two robot cycles in one match cycle).
  std::uint64_t crowded() const { return crowded_; }

 private:
  struct Robot {
    UdpEndpoint devices, intranet;  // the robot's own ports, from its latest hello (0: not heard)
    std::optional<UdpSocket> motors, telemetry, reports;  // serve's, for this robot alone
    std::uint32_t vision_sequence{0}, encoder_sequence{0}, tick_sequence{0};
    bool heard{false};
    // Lost a cycle without a word: the next cycles do not wait for it (a dead robot would cost
    // every cycle the deadline) until it speaks again (a trace, a hello).
    bool absent{false};
    bool spoke{false};  // a valid trace or hello came in this cycle
    CycleTrace last_trace;  // real time: the trace of its latest cycle, kept until a newer one comes
  };
  void drain_robot(int r, Stamp now, RemoteCycle& out);
  std::optional<DecodedDevice> command_in(std::size_t i);
  void discard_backlog(int r);
  void exchange_in_real_time(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts,
                             std::array<RemoteCycle, kRobots>& out);
  void send_percepts(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts, bool tick);
  bool take_hello(int r, const DecodedTrace& hello);
  void send(const UdpEndpoint& to, const std::uint8_t* data, std::size_t size);
  void drain_reports(int robot, RemoteCycle& out);

  ServedRobotsConfig config_;
  std::array<Robot, kRobots> robots_;
  std::array<std::optional<IntranetOpener>, 2> openers_;  // each team's senders' replay windows
  std::optional<UdpSocket> sender_;  // serve's datagrams to the robots
  UdpSendBatch batch_;               // a cycle's, sent together
  UdpReceiveBatch rx_;               // what one socket held, read at once
  std::array<std::uint64_t, 2> coach_sequence_{};
  SealedPacket packet_;
  PacketBuffer devices_;  // a robot's device datagrams of one cycle
  std::array<std::uint8_t, 512> buffer_{};
  std::uint64_t refused_{0}, lost_{0}, unsent_{0}, late_{0}, overruns_{0}, crowded_{0};
  std::optional<std::chrono::steady_clock::time_point> next_cycle_;  // real time: when the next cycle is due
};

}  // namespace coulomb
