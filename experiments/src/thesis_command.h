#pragma once
// `coulomb thesis FIGURE`: one of the thesis's result figures regenerated into
// OUT/<figure>/ — the raw CSV, a gnuplot figure (PNG and SVG) and a README.md with the
// thesis's statement, our numbers, the commands and what differs.
//   fig3.3  ARPL against three absolute localizers on the three tasks of §3.2
//   fig3.4  the world model's time per vision frame, and its decision-ready frames
//   fig6.1  errors and exceptions over 330 minutes with a competition-like fault schedule
//   fig6.2  decisions judged (coulomb audit) for the baseline and every reference learner
// The `short` budget runs in a minute or two (a test runs it); `full` is what is committed.
#include <string>

namespace coulomb {

struct ThesisOptions {
  std::string figure;
  std::string budget{"short"};
  int jobs{1};
  std::string out{"results/thesis"};
  std::string scene{"configs/scenes/msl.xml"};
  std::string baseline{"configs/teams/baseline.xml"};
  std::string drills{"configs/teams/localization-drills.xml"};  // fig3.3's robot
  std::string reference{"results/reference"};  // the learners' folders: <learner>-vs-baseline/params.xml
};

std::string thesis_command(const ThesisOptions& options);

}  // namespace coulomb
