#pragma once
// `coulomb explain`: one agent cycle on a snapshot, every intermediate shown.
#include <string>

namespace coulomb {

struct ExplainOptions {
  std::string team_path;
  std::string snapshot_path;
  bool json{false};
};

// The whole report as text or one JSON document; throws ConfigError on bad input.
std::string explain(const ExplainOptions& options);

}  // namespace coulomb
