#pragma once
// `coulomb report RUN_DIR|SWEEP_DIR --html OUT.html`: one self-contained page of a training run: what
// ran (experiment, learner, budget, seeds, commit), the learning curve, every evaluation with
// its interval (a league's table when the folder has one), the learned θ's changes from its
// starting team, and links to the folder's replays.
#include <string>

namespace coulomb {

struct ReportOptions {
  std::string run_dir;
  std::string html;
};

// Writes the page atomically; returns the line to print. Throws ConfigError naming the file
// for a folder that is not a run folder (no summary.json) or a file that cannot be read.
std::string report_command(const ReportOptions& options);

// The page itself, from a run folder; its links lead from `page_dir`, where it is written.
std::string run_report_html(const std::string& run_dir, const std::string& page_dir);
// A sweep folder's page (coulomb sweep): its plan, the table across training seeds, the curves.
std::string sweep_report_html(const std::string& sweep_dir);

}  // namespace coulomb
