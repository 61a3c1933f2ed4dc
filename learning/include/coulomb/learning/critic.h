#pragma once
// The critic of the delayed-reinforcement learner (thesis §4.2, fig. 4.2): V(s) by a small
// LibTorch network (one tanh hidden layer; hidden = 0 gives a linear critic V = w·s, which
// is tabular TD on one-hot states), trained by
// TD(λ) with eligibility traces. Its TD error is the heuristic reinforcement the actor learns
// from. Weights start from the owner's seeded generator, never LibTorch's global one.
#include <cstdint>
#include <memory>
#include <vector>

namespace coulomb {

class Critic {
 public:
  Critic(int inputs, int hidden, std::uint64_t seed);
  ~Critic();
  Critic(const Critic&) = delete;
  Critic& operator=(const Critic&) = delete;

  double value(const std::vector<double>& state) const;
  // δ = r + γ V(s') − V(s), with V(s') = 0 when `terminal`; then e ← γλ e + ∇_w V(s) and
  // w ← w + α δ e. Returns δ (computed before the weights move). Traces clear after a
  // terminal step.
  double td_update(const std::vector<double>& state, double reward, const std::vector<double>& next, bool terminal,
                   double gamma, double lambda, double rate);
  void reset_traces();

  std::vector<double> weights() const;
  void set_weights(const std::vector<double>& w);  // std::invalid_argument on a wrong length

 private:
  struct Net;
  std::unique_ptr<Net> net_;
};

}  // namespace coulomb
