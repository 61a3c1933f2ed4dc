#pragma once
// Coach-supervised error-correction learning (thesis §4.1, fig. 4.1): during play the coach
// gives field players carrying out a decision it teaches a target for F_move (coach_teacher.h); every `batch_seconds` of
// play θ takes one step down the gradient of the mean squared error between the motion
// F_move(θ) commands and the motion the target commands (both through ψ's speed law, see
// field_autograd.h) over the cycles of the batch, the gradient from LibTorch autograd
// through eq. 2.2. Steps are per-parameter normalised (Adam, in the search space's scaled
// coordinates) because the 1/r² terms make raw gradients span orders of magnitude; θ is then
// clamped into its bounds. Cycles in which ψ chose the kick vector teach nothing.
#include <memory>

#include "coulomb/learning/online_learner.h"

namespace coulomb {

std::unique_ptr<OnlineLearner> make_error_correction_learner(const ExperimentConfig& experiment, const TeamFile& start);

}  // namespace coulomb
