#pragma once
// `coulomb check FILE...`: validates any of coulomb's XML files. Each file is checked against
// the XML Schema for its root element (configs/schemas/, every problem with its line), then
// read by coulomb's own reader for that kind (ranges, names, references: the first problem).
// A folder is an exported bundle: its manifest is verified, then its team, tree and scene.
#include <ostream>
#include <string>
#include <vector>

namespace coulomb {

struct CheckOptions {
  std::vector<std::string> files;
  std::string team;  // a tree is checked against this team's θ (its local and strategy names)
  std::string mdp;   // a policy is checked against this MDP
};

// Writes "FILE: ok (kind)" for each good file to `out`, and one "coulomb: error: FILE:LINE:
// ..." line per problem to `err`; returns the number of files with a problem.
int check_files(const CheckOptions& options, std::ostream& out, std::ostream& err);

}  // namespace coulomb
