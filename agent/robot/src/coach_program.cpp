#include "coach_program.h"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>

#include "coulomb/bundle/manifest.h"
#include "coulomb/coach/base_station.h"
#include "coulomb/coach/station_clock.h"
#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"
#include "stop_signal.h"

namespace coulomb {

namespace {

// Tells the simulator where the station listens: every `period` s while asked to, and at once
// whenever its box link's port changed (a reconnect): serve tells its stations' links apart by
// that port.
class Announcer {
 public:
  Announcer(StationClock& clock, double period) : clock_(clock), period_(period) {}
  void update(const BaseStation& station, double now, bool periodic) {
    const std::uint16_t link = station.refbox() != nullptr ? station.refbox()->local_port() : 0;
    if (!(periodic && now >= next_) && link == announced_link_) return;
    clock_.hello(station.listening_port("udp-intranet").value_or(0), link);
    announced_link_ = link;
    next_ = now + period_;
  }

 private:
  StationClock& clock_;
  double period_;
  double next_{0.0};
  std::uint16_t announced_link_{0};
};

// A cycle at each of the simulator's ticks, with the tick's stamp (station_clock.h), until a
// stop signal or `o.seconds` of wall time; the signal that stopped it, 0 for none. The box
// messages a tick counts are on their way over TCP: the cycle waits for them at most
// `referee_wait` (then runs without them, and the tick counts as late).
int step_station_in_lockstep(const CoachProgramOptions& o, const CoachConfig& config, BaseStation& station,
                             std::ostream& out) {
  StationClock clock({config.simulator->address, config.simulator->listen});
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  // Until the first tick the station's clock is the wall clock's, for the box link's back-off.
  Stamp now = Stamp::from_seconds(0.0);
  bool ticked = false;
  Announcer announcer(clock, 0.1);  // ten times a second until the first tick
  std::uint64_t late_referee = 0;
  int signal = 0;
  while (signal == 0 && (o.seconds <= 0.0 || elapsed() < o.seconds)) {
    if (!ticked) now = Stamp::from_seconds(elapsed());
    station.keep_referee_link(now);
    announcer.update(station, elapsed(), !ticked);
    const auto tick = clock.wait_for_tick(0.05);
    if (tick) {
      now = tick->stamp;
      // Stamps start again at the match's 0: a reconnect timed on the wall clock is due now.
      if (!ticked) station.restart_referee_clock();
      if (!station.await_referee(tick->box_messages, now, config.simulator->referee_wait)) ++late_referee;
      const std::uint64_t sent = station.stats().datagrams_sent;
      station.cycle(now);
      clock.done(now, static_cast<std::uint16_t>(station.stats().datagrams_sent - sent));
      ticked = true;
    }
    signal = wait_for_stop_signal(0.0);
  }
  out << "coulomb-robot: lockstep base station: " << clock.refused() << " clock datagrams refused, " << late_referee
      << " ticks whose referee messages came late" << std::endl;
  return signal;
}

// Cycles on a fixed grid of the wall clock; a late cycle is not made up (the next starts on
// the grid). The signal that stopped it, 0 for none.
// With a <simulator> (serve --realtime) it says where it listens once a second, and at once
// when a port moved (its box link reconnected).
int step_station_on_wall_clock(const CoachProgramOptions& o, const CoachConfig& config, BaseStation& station) {
  std::optional<StationClock> simulator;
  std::optional<Announcer> announcer;
  if (config.simulator) {
    simulator.emplace(StationClock::Config{config.simulator->address, config.simulator->listen});
    announcer.emplace(*simulator, 1.0);
  }
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  double next = 0.0;
  int signal = 0;
  while (signal == 0 && (o.seconds <= 0.0 || elapsed() < o.seconds)) {
    station.cycle(Stamp::from_seconds(elapsed()));
    if (announcer) announcer->update(station, elapsed(), true);
    const double now = elapsed();
    next += config.period;
    if (next < now) next = now - std::fmod(now, config.period) + config.period;
    double wait = next - now;
    if (o.seconds > 0.0) wait = std::min(wait, o.seconds - now);
    if (wait > 0.0) signal = wait_for_stop_signal(wait);
  }
  return signal;
}

}  // namespace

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
      << (config.refbox ? ", referee box " + endpoint_text(*config.refbox) : ", no referee box")
      << std::endl;
  int signal = 0;
  try {
    station->open();
    signal = config.simulator && config.simulator->lockstep ? step_station_in_lockstep(o, config, *station, out)
                             : step_station_on_wall_clock(o, config, *station);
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
