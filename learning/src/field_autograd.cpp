#include "coulomb/learning/field_autograd.h"

#include <torch/torch.h>

namespace coulomb {

void use_one_torch_thread() {
  // Small tensors: one thread is faster here and keeps every run bit-reproducible.
  static const bool once = [] {
    torch::set_num_threads(1);
    return true;
  }();
  (void)once;
}

Vec2 commanded_motion(const Vec2& field, double saturation) {
  const double n = field.norm();
  return n > 0.0 ? Vec2(field * (std::tanh(n / saturation) / n)) : Vec2(0.0, 0.0);
}

FieldLoss field_loss(const Theta& theta, const std::vector<FieldExample>& examples) {
  use_one_torch_thread();
  FieldLoss out;
  out.gradient.assign(theta.size(), 0.0);
  if (examples.empty()) return out;
  // One row per (example, object) term: which θ entries it reads and its fixed geometry.
  std::vector<std::int64_t> charge_at, risk_at, example_of;
  std::vector<double> scale, cos_a, sin_a, targets, saturation, saturated;
  for (std::size_t e = 0; e < examples.size(); ++e) {
    const FieldExample& x = examples[e];
    const Vec2 target = x.saturation > 0.0 ? commanded_motion(x.target, x.saturation) : x.target;
    targets.push_back(target.x());
    targets.push_back(target.y());
    saturation.push_back(x.saturation > 0.0 ? x.saturation : 1.0);
    saturated.push_back(x.saturation > 0.0 ? 1.0 : 0.0);
    for (const FieldExample::Term& t : x.terms) {
      charge_at.push_back(static_cast<std::int64_t>(theta.charge_index(x.local, VectorType::Move, t.kind)));
      risk_at.push_back(static_cast<std::int64_t>(theta.risk_index(x.strategy, VectorType::Move)));
      example_of.push_back(static_cast<std::int64_t>(e));
      scale.push_back(x.bravity / (t.r * t.r));
      const double a = deg_to_rad(t.angle);
      cos_a.push_back(std::cos(a));
      sin_a.push_back(std::sin(a));
    }
  }
  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
  const auto i64 = torch::TensorOptions().dtype(torch::kInt64);
  const auto n = static_cast<std::int64_t>(charge_at.size());
  if (n == 0) return out;  // no object acted on any example: nothing depends on θ
  const auto m = static_cast<std::int64_t>(examples.size());
  torch::Tensor th = torch::from_blob(const_cast<double*>(theta.values().data()), {static_cast<std::int64_t>(theta.size())}, f64)
                         .clone()
                         .set_requires_grad(true);
  torch::Tensor targets_t = torch::from_blob(targets.data(), {m, 2}, f64);
  torch::Tensor field = torch::zeros({m, 2}, f64);
  if (n > 0) {
    const torch::Tensor q = th.index_select(0, torch::from_blob(charge_at.data(), {n}, i64));
    const torch::Tensor k = th.index_select(0, torch::from_blob(risk_at.data(), {n}, i64));
    const torch::Tensor q0 = th[static_cast<std::int64_t>(theta.agent_charge_index())];
    const torch::Tensor magnitude = -k * q0 * q * torch::from_blob(scale.data(), {n}, f64);
    const torch::Tensor force = torch::stack({magnitude * torch::from_blob(cos_a.data(), {n}, f64),
                                              magnitude * torch::from_blob(sin_a.data(), {n}, f64)},
                                             1);
    field = field.index_add(0, torch::from_blob(example_of.data(), {n}, i64), force);
  }
  // u(F) where asked for: tanh(|F|/s)/|F| scales F; the clamp keeps F = 0 differentiable.
  const torch::Tensor norm = field.pow(2).sum(1).clamp_min(1e-24).sqrt();
  const torch::Tensor s_t = torch::from_blob(saturation.data(), {m}, f64);
  const torch::Tensor use = torch::from_blob(saturated.data(), {m}, f64);
  const torch::Tensor factor = use * torch::tanh(norm / s_t) / norm + (1.0 - use);
  const torch::Tensor output = field * factor.unsqueeze(1);
  const torch::Tensor loss = 0.5 * (output - targets_t).pow(2).sum(1).mean();
  loss.backward();
  out.loss = loss.item<double>();
  const torch::Tensor g = th.grad().contiguous();
  std::copy(g.data_ptr<double>(), g.data_ptr<double>() + theta.size(), out.gradient.begin());
  return out;
}

}  // namespace coulomb
