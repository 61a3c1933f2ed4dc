// The coulomb command line. Every command writes its whole output only once it has
// succeeded; bad input gets one line naming file and line, and a non-zero exit.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "coulomb/core/errors.h"
#include "coulomb/decision/tree.h"
#include "coulomb/params/team_file.h"
#include "explain.h"

int main(int argc, char** argv) {
  CLI::App app{"coulomb: layered multi-agent robot soccer (RoboCup MSL) research platform"};
  app.require_subcommand(1);

  coulomb::ExplainOptions explain;
  CLI::App* explain_cmd = app.add_subcommand("explain", "Run one agent cycle on a snapshot and show every step");
  explain_cmd->add_option("--team", explain.team_path, "Team file (θ + tree)")->required()->check(CLI::ExistingFile);
  explain_cmd->add_option("--snapshot", explain.snapshot_path, "Snapshot of one cycle's percepts")
      ->required()
      ->check(CLI::ExistingFile);
  explain_cmd->add_flag("--json", explain.json, "Print one JSON document");

  std::string tree_team;
  CLI::App* tree_cmd = app.add_subcommand("tree", "Print a team's decision tree as a Graphviz DOT graph");
  tree_cmd->add_option("--team", tree_team, "Team file")->required()->check(CLI::ExistingFile);

  CLI11_PARSE(app, argc, argv);
  try {
    std::string output;
    if (*explain_cmd) {
      output = coulomb::explain(explain);
    } else if (*tree_cmd) {
      const coulomb::TeamFile team = coulomb::load_team_file(tree_team);
      output = coulomb::tree_to_dot(*coulomb::load_tree(team.tree_path, team.theta));
    }
    std::cout << output;
    return std::cout.good() ? 0 : 1;
  } catch (const coulomb::ConfigError& e) {
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 1;
  }
}
