#pragma once
// The base station's own settings (configs/robots/*.xml, root <coulomb-coach>, configs/README.md
// "Base-station file"): its cycle, the team's name and address as the referee box knows them,
// the box's address, and the intranet channels it hears its players on and speaks to them
// through, each looked up by name in the ChannelRegistry as a robot's devices are.
#include <optional>
#include <string>
#include <vector>

#include "coulomb/coach/line_pose.h"
#include "coulomb/gate/channel_registry.h"
#include "coulomb/gate/channel_spec.h"
#include "coulomb/gate/udp_channels.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

constexpr int kCoachConfigFormatVersion = 1;

struct CoachConfig {
  std::string file;
  double period{1.0 / 30.0};  // s between cycles
  std::string team_name{"coulomb"};
  // The team's address as the box names it in a command's targetTeam (mslrb2015 uses the
  // team's multicast group, e.g. 224.16.32.74); a command for another address is the opponent's.
  std::string team_address;
  // The colour its players take themselves for (their robot files'); unset: the team file's.
  std::optional<TeamColor> color;
  std::optional<UdpEndpoint> refbox;  // none: no referee box (a rehearsal, a test)
  double refbox_retry_max{8.0};       // s: the reconnect back-off's ceiling
  double worldstate_period{0.1};      // s between worldstates to the box
  double relay_seconds{1.0};          // s the newest referee commands are sent again to the players
  // A simulator that plays the station's world (coulomb serve, station_clock.h): with
  // `lockstep` it steps the station, a cycle at each of its ticks; on the wall clock the
  // station only tells it where it listens (a hello once a second, and when a port moved).
  struct Simulator {
    UdpEndpoint address;
    UdpEndpoint listen{"127.0.0.1", 0};
    bool lockstep{true};
    // s a lockstep cycle waits for the box messages its tick counts (serve writes half its deadline).
    double referee_wait{2.0};
  };
  std::optional<Simulator> simulator;
  std::vector<ChannelSpec> inputs, outputs;
};

// ConfigError naming the file and line for anything wrong, a channel's options included.
CoachConfig load_coach_config(const std::string& path, const ChannelRegistry& registry);
CoachConfig parse_coach_config(const std::string& text, const std::string& name, const ChannelRegistry& registry);

// The field of a scene file (its <field length= width=>, the scene's defaults without them):
// the coach places its players on the field the team was trained on.
FieldSize load_field_size(const std::string& scene_path);

}  // namespace coulomb
