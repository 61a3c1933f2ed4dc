#pragma once
// The Gate layer (thesis §2.1, §5.1): the only layer that touches the world. Input channels
// (vision, encoders, refbox, intranet, ...) fill the raw percepts; output channels (motor
// drivers, kicker, intranet) execute commands. Swapping a device means swapping one channel.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/core/stamp.h"
#include "coulomb/protocol/fault_report.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

class InputChannel {
 public:
  virtual ~InputChannel() = default;
  virtual std::string name() const = 0;
  // (Re)connects the device; the supervisor calls it again when it restarts the gate.
  virtual void open() {}
  // Adds what arrived since the last call; a datagram it refuses is a FaultReport (reporter
  // Gate) in `faults`. Throws when the device has failed.
  virtual void read(Stamp now, RawPercepts& into, FaultReports& faults) = 0;
  // A lockstep clock (a simulator that steps the robot, coulomb serve): waits up to `seconds`
  // for the next cycle's tick and gives its stamp, keeping what came before it for read().
  // nullopt when no tick came in time.
  virtual bool is_cycle_clock() const { return false; }
  // The UDP port it listens on once open (a robot file may leave the kernel to pick one).
  virtual std::optional<std::uint16_t> listening_port() const { return std::nullopt; }
  virtual std::optional<Stamp> wait_for_cycle(double /*seconds*/) { return std::nullopt; }
};

class OutputChannel {
 public:
  virtual ~OutputChannel() = default;
  virtual std::string name() const = 0;
  virtual void open() {}
  virtual void write(const ActuatorCommand& command) = 0;
};

class Gate {
 public:
  void add_input(std::unique_ptr<InputChannel> channel);
  void add_output(std::unique_ptr<OutputChannel> channel);

  void open();
  // Clears `into`, stamps it and lets every input channel fill it.
  void read(Stamp now, RawPercepts& into, FaultReports& faults);
  void write(const ActuatorCommand& command);
  void restart() { open(); }
  // The first input channel that is a lockstep clock waits for its tick (InputChannel);
  // nullopt at once when no channel is one.
  bool has_cycle_clock() const;
  // The listening port of the first input channel named `channel` that has one.
  std::optional<std::uint16_t> listening_port(const std::string& channel) const;
  std::optional<Stamp> wait_for_cycle(double seconds);

  std::vector<std::string> channel_names() const;

 private:
  std::vector<std::unique_ptr<InputChannel>> inputs_;
  std::vector<std::unique_ptr<OutputChannel>> outputs_;
};

}  // namespace coulomb
