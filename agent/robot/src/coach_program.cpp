#include "coach_program.h"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "coulomb/bundle/manifest.h"
#include "coulomb/coach/base_station.h"
#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"
#include "stop_signal.h"

namespace coulomb {

int run_coach(const CoachProgramOptions& o, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const ChannelRegistry registry = ChannelRegistry::with_builtin_channels();
  std::unique_ptr<BaseStation> station;
  CoachConfig config;
  TeamFile team;
  try {
    verify_bundle(o.bundle);
    const std::string coach_file = o.coach_file.empty() ? o.bundle + "/coach.xml" : o.coach_file;
    if (!fs::is_regular_file(coach_file))
      throw ConfigError(coach_file, 0, "no base-station file: give --config COACH.xml (see configs/robots/base-station.xml)");
    config = load_coach_config(coach_file, registry);
    team = load_team_file(o.bundle + "/" + kBundleTeam);
    const std::string scene = o.bundle + "/scene.xml";
    if (!fs::is_regular_file(scene)) throw ConfigError(scene, 0, "the bundle has no scene.xml: the field comes from it");
    const FieldSize field = load_field_size(scene);
    // The relay's session: the system clock in µs at start (its low 32 bits), so a station
    // started again is a new session to its players.
    const auto session = static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
    station = std::make_unique<BaseStation>(config, team, field,
                                            make_gate(config.inputs, config.outputs, config.file, registry), session);
  } catch (const std::exception& e) {  // ConfigError names its file and line
    err << "coulomb-robot: error: " << e.what() << "\n";
    return 2;
  }

  out << "coulomb-robot: base station of team '" << team.name << "', " << 1.0 / config.period << " Hz"
      << (config.refbox ? ", referee box " + config.refbox->address + ":" + std::to_string(config.refbox->port) : ", no referee box")
      << std::endl;
  int signal = 0;
  try {
    station->open();
    // Cycles start on a fixed grid; a late cycle is not made up (the next starts on the grid).
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
    double next = 0.0;
    while (signal == 0 && (o.seconds <= 0.0 || elapsed() < o.seconds)) {
      station->cycle(Stamp::from_seconds(elapsed()));
      const double now = elapsed();
      next += config.period;
      if (next < now) next = now - std::fmod(now, config.period) + config.period;
      double wait = next - now;
      if (o.seconds > 0.0) wait = std::min(wait, o.seconds - now);
      if (wait > 0.0) signal = wait_for_stop_signal(wait);
    }
  } catch (const std::exception& e) {  // a socket that cannot be bound
    err << "coulomb-robot: error: " << e.what() << "\n";
    return 1;
  }
  unblock_stop_signals();
  const BaseStationStats& s = station->stats();
  out << "coulomb-robot: base station stopped" << (signal != 0 ? (signal == SIGTERM ? " by SIGTERM" : " by SIGINT") : "")
      << " after " << s.cycles << " cycles: " << s.reports << " reports taken, " << s.refused + s.faults
      << " refused, " << s.relayed << " referee commands relayed, " << s.datagrams_sent << " datagrams sent" << std::endl;
  return 0;
}

}  // namespace coulomb
