#include "coulomb/learning/critic.h"

#include "torch_module.h"

namespace coulomb {

// The network itself is in the LibTorch module (torch/critic_torch.cpp).
struct Critic::Net {
  std::unique_ptr<torch_module::CriticNet> impl;
};

Critic::Critic(int inputs, int hidden, std::uint64_t seed)
    : net_(std::make_unique<Net>(Net{torch_module::api().make_critic(inputs, hidden, seed)})) {}

Critic::~Critic() = default;

void Critic::reset_traces() { net_->impl->reset_traces(); }

double Critic::value(const std::vector<double>& state) const { return net_->impl->value(state); }

double Critic::td_update(const std::vector<double>& state, double reward, const std::vector<double>& next, bool terminal,
                         double gamma, double lambda, double rate) {
  return net_->impl->td_update(state, reward, next, terminal, gamma, lambda, rate);
}

std::vector<double> Critic::weights() const { return net_->impl->weights(); }

void Critic::set_weights(const std::vector<double>& w) { net_->impl->set_weights(w); }

}  // namespace coulomb
