#pragma once
// `coulomb mdp solve FILE.xml`.
#include <cstdint>
#include <optional>
#include <string>

namespace coulomb {

struct MdpCommandOptions {
  std::string file;
  std::string method{"value-iteration"};  // value-iteration | policy-evaluation | q-learning
  std::optional<double> gamma;            // default: the file's
  std::string policy{"uniform"};          // for policy-evaluation: uniform or a policy file
  int episodes{5000};
  std::uint64_t seed{1};
  double tolerance{1e-10};
  bool json{false};
};

std::string mdp_solve(const MdpCommandOptions& options);

}  // namespace coulomb
