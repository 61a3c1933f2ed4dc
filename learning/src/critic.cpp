#include "coulomb/learning/critic.h"

#include "coulomb/learning/field_autograd.h"

#include <torch/torch.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace coulomb {

struct Critic::Net {
  int inputs{0}, hidden{0};
  std::vector<torch::Tensor> params;  // hidden > 0: W1 [h x n], b1 [h], W2 [1 x h], b2 [1]; else w [1 x n]
  std::vector<torch::Tensor> traces;

  torch::Tensor input(const std::vector<double>& s) const {
    if (static_cast<int>(s.size()) != inputs) throw std::invalid_argument("critic state has the wrong size");
    return torch::from_blob(const_cast<double*>(s.data()), {inputs}, torch::TensorOptions().dtype(torch::kFloat64)).clone();
  }
  torch::Tensor forward(const torch::Tensor& x) const {
    if (hidden == 0) return params[0].matmul(x).squeeze();
    const torch::Tensor h = torch::tanh(params[0].matmul(x) + params[1]);
    return (params[2].matmul(h) + params[3]).squeeze();
  }
};

Critic::Critic(int inputs, int hidden, std::uint64_t seed) : net_(std::make_unique<Net>()) {
  use_one_torch_thread();
  net_->inputs = inputs;
  net_->hidden = hidden;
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
    net_->params = {torch::zeros({1, inputs}, f64)};
  } else {
    net_->params = {uniform({hidden, inputs}, inputs), uniform({hidden}, inputs), uniform({1, hidden}, hidden),
                    torch::zeros({1}, f64)};
  }
  for (auto& p : net_->params) p.set_requires_grad(true);
  reset_traces();
}

Critic::~Critic() = default;

void Critic::reset_traces() {
  net_->traces.clear();
  for (const auto& p : net_->params) net_->traces.push_back(torch::zeros_like(p).detach());
}

double Critic::value(const std::vector<double>& state) const {
  torch::NoGradGuard no_grad;
  return net_->forward(net_->input(state)).item<double>();
}

double Critic::td_update(const std::vector<double>& state, double reward, const std::vector<double>& next, bool terminal,
                         double gamma, double lambda, double rate) {
  const double next_value = terminal ? 0.0 : value(next);
  for (auto& p : net_->params) p.mutable_grad() = torch::Tensor();
  const torch::Tensor v = net_->forward(net_->input(state));
  v.backward();
  const double delta = reward + gamma * next_value - v.item<double>();
  {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < net_->params.size(); ++i) {
      net_->traces[i].mul_(gamma * lambda).add_(net_->params[i].grad());
      net_->params[i].add_(net_->traces[i], rate * delta);
    }
  }
  if (terminal) reset_traces();
  return delta;
}

std::vector<double> Critic::weights() const {
  std::vector<double> w;
  for (const auto& p : net_->params) {
    const torch::Tensor c = p.detach().contiguous();
    w.insert(w.end(), c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
  }
  return w;
}

void Critic::set_weights(const std::vector<double>& w) {
  std::size_t need = 0;
  for (const auto& p : net_->params) need += static_cast<std::size_t>(p.numel());
  if (w.size() != need) throw std::invalid_argument("critic weights have the wrong length");
  torch::NoGradGuard no_grad;
  std::size_t at = 0;
  for (auto& p : net_->params) {
    double* d = p.data_ptr<double>();
    for (std::int64_t i = 0; i < p.numel(); ++i) d[i] = w[at++];
  }
}

}  // namespace coulomb
