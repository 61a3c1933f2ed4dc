// The critic's network in LibTorch (critic.h describes it).
#include <torch/torch.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "torch/module_parts.h"

namespace coulomb::torch_module {
namespace {

class TorchCritic final : public CriticNet {
 public:
  TorchCritic(int inputs, int hidden, std::uint64_t seed) : inputs_(inputs), hidden_(hidden) {
    std::mt19937_64 rng(seed);
    const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
    auto uniform = [&](std::vector<std::int64_t> shape, int fan_in) {
      torch::Tensor t = torch::empty(shape, f64);
      const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
      std::uniform_real_distribution<double> u(-bound, bound);
      double* p = t.data_ptr<double>();
      for (std::int64_t i = 0; i < t.numel(); ++i) p[i] = u(rng);
      return t;
    };
    if (hidden == 0) {
      params_ = {torch::zeros({1, inputs}, f64)};
    } else {
      params_ = {uniform({hidden, inputs}, inputs), uniform({hidden}, inputs), uniform({1, hidden}, hidden),
                 torch::zeros({1}, f64)};
    }
    for (auto& p : params_) p.set_requires_grad(true);
    reset_traces();
  }

  double value(const std::vector<double>& state) const override {
    torch::NoGradGuard no_grad;
    return forward(input(state)).item<double>();
  }

  double td_update(const std::vector<double>& state, double reward, const std::vector<double>& next, bool terminal,
                   double gamma, double lambda, double rate) override {
    const double next_value = terminal ? 0.0 : value(next);
    for (auto& p : params_) p.mutable_grad() = torch::Tensor();
    const torch::Tensor v = forward(input(state));
    v.backward();
    const double delta = reward + gamma * next_value - v.item<double>();
    {
      torch::NoGradGuard no_grad;
      for (std::size_t i = 0; i < params_.size(); ++i) {
        traces_[i].mul_(gamma * lambda).add_(params_[i].grad());
        params_[i].add_(traces_[i], rate * delta);
      }
    }
    if (terminal) reset_traces();
    return delta;
  }

  void reset_traces() override {
    traces_.clear();
    for (const auto& p : params_) traces_.push_back(torch::zeros_like(p).detach());
  }

  std::vector<double> weights() const override {
    std::vector<double> w;
    for (const auto& p : params_) {
      const torch::Tensor c = p.detach().contiguous();
      w.insert(w.end(), c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
    }
    return w;
  }

  void set_weights(const std::vector<double>& w) override {
    std::size_t need = 0;
    for (const auto& p : params_) need += static_cast<std::size_t>(p.numel());
    if (w.size() != need) throw std::invalid_argument("critic weights have the wrong length");
    torch::NoGradGuard no_grad;
    std::size_t at = 0;
    for (auto& p : params_) {
      double* d = p.data_ptr<double>();
      for (std::int64_t i = 0; i < p.numel(); ++i) d[i] = w[at++];
    }
  }

 private:
  torch::Tensor input(const std::vector<double>& s) const {
    if (static_cast<int>(s.size()) != inputs_) throw std::invalid_argument("critic state has the wrong size");
    return torch::from_blob(const_cast<double*>(s.data()), {inputs_}, torch::TensorOptions().dtype(torch::kFloat64)).clone();
  }
  torch::Tensor forward(const torch::Tensor& x) const {
    if (hidden_ == 0) return params_[0].matmul(x).squeeze();
    const torch::Tensor h = torch::tanh(params_[0].matmul(x) + params_[1]);
    return (params_[2].matmul(h) + params_[3]).squeeze();
  }

  int inputs_{0}, hidden_{0};
  std::vector<torch::Tensor> params_;  // hidden > 0: W1 [h x n], b1 [h], W2 [1 x h], b2 [1]; else w [1 x n]
  std::vector<torch::Tensor> traces_;
};

}  // namespace

std::unique_ptr<CriticNet> make_critic_torch(int inputs, int hidden, std::uint64_t seed) {
  return std::make_unique<TorchCritic>(inputs, hidden, seed);
}

}  // namespace coulomb::torch_module
