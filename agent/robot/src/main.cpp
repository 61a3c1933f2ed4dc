// coulomb-robot --bundle DIR [--player N] [--config ROBOT.xml] [--seconds S]
// coulomb-robot --bundle DIR --coach [--config COACH.xml] [--seconds S]
#include <iostream>

#include <CLI/CLI.hpp>

#include "coach_program.h"
#include "robot_program.h"
#include "stop_signal.h"

int main(int argc, char** argv) {
  // Blocked before any thread starts, so every thread inherits it and only the program's
  // sigtimedwait takes the stop signal.
  coulomb::block_stop_signals();

  std::string bundle, config;
  double seconds = 0.0;
  int player = 0;
  bool coach = false;
  CLI::App app{"A robot of a coulomb team, or its base station: an exported bundle on the wall clock"};
  app.add_option("--bundle", bundle, "Bundle folder written by coulomb export")->required();
  auto* player_option = app.add_option("--player", player, "Player number 1..5 (1 keeps goal); overrides the robot file")
                            ->check(CLI::Range(1, 5));
  app.add_flag("--coach", coach, "Run the team's base station (the coach agent and the referee-box link)")
      ->excludes(player_option);
  app.add_option("--config", config, "Robot file, or with --coach the base-station file (default: the bundle's "
                                     "robot.xml or coach.xml)");
  app.add_option("--seconds", seconds, "Stop after this many seconds, as on SIGTERM")->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (coach) return coulomb::run_coach({bundle, config, seconds}, std::cout, std::cerr);
  coulomb::RobotProgramOptions o;
  o.bundle = bundle;
  o.robot_file = config;
  o.seconds = seconds;
  if (player != 0) o.player = player;
  return coulomb::run_robot(o, std::cout, std::cerr);
}
