// coulomb-robot --bundle DIR [--player N] [--config ROBOT.xml] [--seconds S]
#include <iostream>

#include <CLI/CLI.hpp>

#include "robot_program.h"

int main(int argc, char** argv) {
  // Blocked before any thread starts, so every thread inherits it and only run_robot's
  // sigtimedwait takes the stop signal.
  coulomb::block_stop_signals();

  coulomb::RobotProgramOptions o;
  int player = 0;
  CLI::App app{"One robot of a coulomb team: the five layers of an exported bundle on the wall clock"};
  app.add_option("--bundle", o.bundle, "Bundle folder written by coulomb export")->required();
  app.add_option("--player", player, "Player number 1..5 (1 keeps goal); overrides the robot file")
      ->check(CLI::Range(1, 5));
  app.add_option("--config", o.robot_file, "Robot file (default: the bundle's robot.xml)");
  app.add_option("--seconds", o.seconds, "Stop after this many seconds, as on SIGTERM")
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (player != 0) o.player = player;
  return coulomb::run_robot(o, std::cout, std::cerr);
}
