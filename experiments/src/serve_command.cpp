#include "serve_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/env/mjcf.h"
#include "served_robots.h"
#include "served_stations.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;

}  // namespace

MatchResult serve_match(const ServeOptions& o, std::ostream& out) {
  if (o.robots.empty()) throw std::invalid_argument("--robots FOLDER is required: the robot files are written there");
  if (!(o.deadline > 0.0 && o.deadline <= 60.0)) throw std::invalid_argument("--deadline must be in (0, 60] s");
  if (!(o.start_timeout > 0.0 && o.start_timeout <= 3600.0)) throw std::invalid_argument("--start-timeout must be in (0, 3600] s");
  parse_endpoint(o.address + ":0");  // a dotted quad, or std::invalid_argument
  MatchConfig config = match_config(o.match);

  ServedRobotsConfig net_config;
  net_config.address = o.address;
  net_config.deadline = o.deadline;
  net_config.keys = {IntranetKey::generate(), IntranetKey::generate()};  // fresh secrets per match
  net_config.realtime = o.realtime;
  net_config.period = config.scene.control_period();
  ServedRobots robots(net_config);
  config.remote = &robots;
  ServedStationsConfig station_config;
  station_config.address = o.address;
  station_config.deadline = o.deadline;
  station_config.keys = net_config.keys;
  station_config.realtime = o.realtime;
  ServedStations stations(station_config);
  config.stations = &stations;
  Match game(config);  // refuses faults the robots cannot take, and opens the log, before any file is written

  if (!fs::exists(o.robots)) {
    fs::create_directories(o.robots);
    fs::permissions(o.robots, fs::perms::owner_all);  // the team keys live here
  } else if (!fs::is_directory(o.robots)) {
    throw std::invalid_argument("--robots " + o.robots + ": not a folder");
  }
  const char* key_files[2] = {"magenta.key", "cyan.key"};
  for (int team = 0; team < 2; ++team) {
    const fs::path key = fs::path(o.robots) / key_files[team];
    // A secret goes into a regular file of its own, never through a link or into a FIFO.
    if (fs::exists(fs::symlink_status(key)) && !fs::is_regular_file(fs::symlink_status(key)))
      throw std::invalid_argument(key.string() + ": not a regular file; the team key is not written through it");
    write_file_atomically(key.string(), net_config.keys[static_cast<std::size_t>(team)].file_text(), 0600);
  }
  for (int r = 0; r < kRobots; ++r) {
    const std::string name = robot_name(team_of(r), r % kPlayersPerTeam);
    // A checkpoint of an earlier served match would restore that game's state into this one.
    fs::remove(fs::path(o.robots) / (name + ".checkpoint"));
    write_file_atomically((fs::path(o.robots) / (name + ".xml")).string(),
                          robots.robot_file(r, config.scene.control_period(), key_files[team_of(r)],
                                            o.checkpoints ? name + ".checkpoint" : ""));
  }
  const char* station_files[2] = {"magenta-station.xml", "cyan-station.xml"};
  for (int team = 0; team < 2; ++team)
    write_file_atomically((fs::path(o.robots) / station_files[team]).string(),
                          stations.station_file(team, (team == 0 ? config.home : config.away).name,
                                                config.scene.control_period(), key_files[team]));
  out << "coulomb serve: robot files in " << o.robots << " (m1.xml .. c5.xml, magenta-station.xml, cyan-station.xml); waiting up to "
      << o.start_timeout << " s for the robots and base stations" << std::endl;
  const auto waited_from = std::chrono::steady_clock::now();
  const std::vector<int> missing = robots.wait_for_robots(o.start_timeout);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - waited_from).count();
  const std::vector<int> missing_stations = stations.wait_for_stations(std::max(0.0, o.start_timeout - waited));
  if (!missing.empty() || !missing_stations.empty()) {
    std::string names;
    for (int r : missing) names += (names.empty() ? "" : ", ") + robot_name(team_of(r), r % kPlayersPerTeam);
    for (int t : missing_stations) names += (names.empty() ? "" : ", ") + std::string(t == 0 ? "the Magenta" : "the Cyan") + " base station";
    throw std::runtime_error("not up after " + std::to_string(o.start_timeout) + " s: " + names);
  }
  out << "coulomb serve: all ten robots and both base stations up; playing " << (o.realtime ? "in real time" : "in lockstep") << std::endl;
  const auto started = std::chrono::steady_clock::now();
  MatchResult result = game.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (o.realtime) {
    out << "coulomb serve: " << result.cycles << " cycles in " << wall << " s of wall time (real time); " << robots.lost()
        << " robot-cycles without a new command, " << robots.overruns() << " cycles started late, " << robots.crowded() << " team reports without room, " << robots.refused()
        << " datagrams refused, " << robots.unsent() << " not sent" << std::endl;
    out << "coulomb serve: base stations: " << stations.box_commands() << " referee commands sent, "
        << stations.box().worldstates << " worldstates received (" << stations.box().refused << " refused), "
        << stations.refused() << " datagrams refused" << std::endl;
    return result;
  }
  out << "coulomb serve: " << result.cycles << " cycles in " << wall << " s of wall time; " << robots.lost()
      << " robot-cycles lost (no trace by the deadline; " << robots.late() << " came later), " << robots.refused()
      << " datagrams refused, " << robots.unsent() << " not sent" << std::endl;
  out << "coulomb serve: base stations: " << stations.lost() << " station-cycles lost (" << stations.late()
      << " of their datagrams dropped with them), " << stations.box_commands()
      << " referee commands sent, " << stations.box().worldstates << " worldstates received (" << stations.box().refused
      << " refused), " << stations.refused() << " datagrams refused, " << stations.unsent() << " not sent" << std::endl;
  return result;
}

}  // namespace coulomb
