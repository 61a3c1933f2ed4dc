#pragma once
// coulomb-robot --coach: the team's base station. It verifies the bundle, reads the team
// (strategies, colour) and the field from it and its own base-station file (cycle, referee
// box, intranet channels), then runs the coach agent on the wall clock until SIGTERM or
// SIGINT (or `seconds`): the players' reports in, the coach's datagrams and the referee
// box's relayed commands out, the team's worldstate to the box.
#include <iosfwd>
#include <string>

namespace coulomb {

struct CoachProgramOptions {
  std::string bundle;
  std::string coach_file;  // empty: the bundle's coach.xml
  double seconds{0.0};     // > 0: stop after this long, as on SIGTERM
};

// Exit status: 0 after a clean stop, 2 for a bad bundle or base-station file, 1 when it
// cannot run (one line on `err`). SIGTERM and SIGINT must be blocked (block_stop_signals).
int run_coach(const CoachProgramOptions& options, std::ostream& out, std::ostream& err);

}  // namespace coulomb
