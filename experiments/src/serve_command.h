#pragma once
// `coulomb serve`: the MuJoCo match with its ten robots as coulomb-robot processes, stepped in
// lockstep over loopback, or in real time on their own clocks (served_robots.h). It writes each robot's robot file and the two team
// keys into a folder, waits for the robots, plays the match and writes the same replay log
// `coulomb match` writes with the same seed. The two base stations are coulomb-robot --coach
// processes too (served_stations.h): serve is their referee box and carries their intranet.
#include <iosfwd>
#include <string>

#include "match_command.h"

namespace coulomb {

struct ServeOptions {
  MatchOptions match;
  std::string robots;  // folder for the robot files (m1.xml .. c5.xml), team keys and checkpoints
  std::string address{"127.0.0.1"};
  double deadline{2.0};        // s a cycle waits for a robot
  double start_timeout{60.0};  // s to wait for every robot to come up
  // Each robot writes its checkpoint (every match second, as the in-process stacks take theirs)
  // to the robots folder, to resume from after a restart; false: in memory only.
  bool checkpoints{true};
  // Real time (1x): the robots on their own clocks, a cycle every control period of wall time
  // (served_robots.h); the log is then the robots' own timing's, not the in-process match's.
  bool realtime{false};
};

// Throws ConfigError / std::invalid_argument for bad input (before anything is written) and
// std::runtime_error for robots that do not come up.
MatchResult serve_match(const ServeOptions& options, std::ostream& out);

}  // namespace coulomb
