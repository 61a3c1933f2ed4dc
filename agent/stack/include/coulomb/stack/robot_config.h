#pragma once
// One robot's own settings (configs/robots/*.xml, root <coulomb-robot>, configs/README.md):
// which player it is, its cycle, where its checkpoint lives and its devices, each a channel
// looked up by name in the ChannelRegistry. The team (θ, tree) and the drive come from the
// bundle; this file is what differs from one robot of the team to the next.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/gate/channel_registry.h"
#include "coulomb/gate/channel_spec.h"
#include "coulomb/gate/gate.h"
#include "coulomb/gate/udp_channels.h"
#include "coulomb/protocol/localization.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

constexpr int kRobotConfigFormatVersion = 1;

struct RobotConfig {
  std::string file;
  int player_number{1};  // 1..5; player 1 keeps goal
  // The colour the team plays in this match (the referee box assigns one per match); none:
  // the team file's.
  std::optional<TeamColor> color;
  double period{1.0 / 30.0};      // s between cycle starts
  double watchdog_timeout{0.2};   // s a cycle may run before the watchdog trips (RobotDriver)
  std::string checkpoint_path;    // absolute, or relative to the robot file's folder
  double checkpoint_interval{1.0};  // s
  // Where a lockstep robot sends its decision trace after each cycle (trace_wire.h): the
  // simulator that steps it. Required with a lockstep clock, refused without one.
  std::optional<UdpEndpoint> telemetry;
  std::vector<ChannelSpec> inputs, outputs;
  // <world-model>: this robot's localization in place of the team file's, and the field it
  // plays on (an absolute localizer's map; MSL's 18 m x 12 m unless given).
  std::optional<Localization> localization;
  double field_length{18.0}, field_width{12.0};
};

// ConfigError naming the file and line for anything wrong, a channel's options included:
// every channel is built once here (no device is opened) so a bad option is found now.
RobotConfig load_robot_config(const std::string& path, const ChannelRegistry& registry);
RobotConfig parse_robot_config(const std::string& text, const std::string& name, const ChannelRegistry& registry);

// The robot's gate: its channels in file order, not yet opened.
std::unique_ptr<Gate> make_gate(const RobotConfig& config, const ChannelRegistry& registry);

}  // namespace coulomb
