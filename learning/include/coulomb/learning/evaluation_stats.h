#pragma once
// Statistics for comparing teams over seeded matches: bootstrap confidence intervals, the
// exact two-sided sign test, and Bradley–Terry ratings for a league.
#include <cstdint>
#include <string>
#include <vector>

namespace coulomb {

struct Interval {
  double low{0.0}, high{0.0};
};

// Percentile bootstrap of the mean of `samples` (each sample one resampling unit, e.g. the
// goal difference of a pair of side-swapped matches), from a generator seeded with `seed`.
Interval bootstrap_mean_interval(const std::vector<double>& samples, double level, int resamples, std::uint64_t seed);

// Two-sided exact binomial sign test of wins against losses (draws carry no sign):
// P(at least as extreme | p = 1/2).
double sign_test_p_value(int wins, int losses);

// Bradley–Terry strengths from a win matrix (wins[i][j]: i beat j; a draw counts half to
// each), by the minorise–maximise iteration; returned as ratings on the Elo scale,
// 400 log10(strength), centred on 0.
std::vector<double> bradley_terry_ratings(const std::vector<std::vector<double>>& wins, int iterations = 10000);

}  // namespace coulomb
