#pragma once
// What coulomb-robot does, apart from its command line: verify the bundle, build the robot's
// stack from the bundle (team, tree, the scene's drive) and its robot file (player, cycle,
// checkpoint, channels), run it on the wall clock until SIGTERM or SIGINT (or `seconds`),
// then stop within a cycle and write the checkpoint.
#include <iosfwd>
#include <optional>
#include <string>

namespace coulomb {

struct RobotProgramOptions {
  std::string bundle;
  std::string robot_file;  // empty: the bundle's robot.xml
  std::optional<int> player;  // overrides the robot file's player number
  double seconds{0.0};        // > 0: stop after this long, as on SIGTERM
};

// Exit status: 0 after a clean stop, 2 for a bad bundle or robot file, 1 when the robot
// cannot run (one line on `err` for both).
// SIGTERM and SIGINT must be blocked in the calling thread (and so in the threads it starts)
// before the call: run_robot waits for them with sigtimedwait.
int run_robot(const RobotProgramOptions& options, std::ostream& out, std::ostream& err);

}  // namespace coulomb
