#pragma once
// `coulomb thesis fig3.3` and `fig3.4`: ARPL against the absolute localizers (thesis §3.2).
//   fig3.3  the three tasks (follow the ball, dribble to the goal, go to a position) for every
//           world model and landmark-dropout rate: success rate with its interval, and the error
//   fig3.4  per vision frame: the world-model step's time and the share of decision-ready worlds
#include <string>

#include "thesis_command.h"

namespace coulomb {

std::string fig3_3(const ThesisOptions& options);
std::string fig3_4(const ThesisOptions& options);

}  // namespace coulomb
