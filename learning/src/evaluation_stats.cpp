#include "coulomb/learning/evaluation_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace coulomb {

Interval bootstrap_mean_interval(const std::vector<double>& samples, double level, int resamples, std::uint64_t seed) {
  if (samples.empty()) throw std::invalid_argument("bootstrap of no samples");
  if (!(level > 0.0 && level < 1.0) || resamples < 10) throw std::invalid_argument("bootstrap: bad level or resamples");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, samples.size() - 1);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) sum += samples[pick(rng)];
    m = sum / static_cast<double>(samples.size());
  }
  std::sort(means.begin(), means.end());
  const double tail = (1.0 - level) / 2.0;
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(means.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, means.size() - 1);
    return means[lo] + (pos - static_cast<double>(lo)) * (means[hi] - means[lo]);
  };
  return {at(tail), at(1.0 - tail)};
}

double sign_test_p_value(int wins, int losses) {
  const int n = wins + losses;
  if (n == 0) return 1.0;
  const int k = std::min(wins, losses);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space to stay exact for large n.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

std::vector<double> bradley_terry_ratings(const std::vector<std::vector<double>>& wins, int iterations) {
  const std::size_t n = wins.size();
  std::vector<double> p(n, 1.0);
  for (int it = 0; it < iterations; ++it) {
    std::vector<double> next(n, 0.0);
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double w = 0.0, denominator = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        w += wins[i][j];
        const double games = wins[i][j] + wins[j][i];
        if (games > 0.0) denominator += games / (p[i] + p[j]);
      }
      // A team that never won is kept just above zero so the ratings stay finite.
      next[i] = denominator > 0.0 ? std::max(w, 1e-3) / denominator : p[i];
    }
    const double g = std::exp(std::accumulate(next.begin(), next.end(), 0.0, [](double a, double x) { return a + std::log(x); }) /
                              static_cast<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
      next[i] /= g;
      change = std::max(change, std::abs(next[i] - p[i]));
    }
    p = next;
    if (change < 1e-12) break;
  }
  std::vector<double> ratings(n);
  for (std::size_t i = 0; i < n; ++i) ratings[i] = 400.0 * std::log10(p[i]);
  return ratings;
}

}  // namespace coulomb
