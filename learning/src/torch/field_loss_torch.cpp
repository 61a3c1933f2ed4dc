// Eq. 2.2's loss and its gradient over θ by LibTorch autograd (the rows are built in
// field_autograd.cpp, which says what they mean).
#include <torch/torch.h>

#include <algorithm>

#include "torch_module.h"
#include "torch/module_parts.h"

namespace coulomb::torch_module {

FieldGradient field_loss_torch(const FieldRows& rows) {
  FieldGradient out;
  out.gradient.assign(rows.theta.size(), 0.0);
  const auto n = static_cast<std::int64_t>(rows.charge_at.size());
  const auto m = static_cast<std::int64_t>(rows.saturation.size());
  if (n == 0 || m == 0) return out;  // no object acted on any example: nothing depends on θ
  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
  const auto i64 = torch::TensorOptions().dtype(torch::kInt64);
  // from_blob does not copy and never writes: the const_casts only satisfy its signature.
  const auto doubles = [&](const std::vector<double>& v, std::vector<std::int64_t> shape) {
    return torch::from_blob(const_cast<double*>(v.data()), shape, f64);
  };
  const auto indices = [&](const std::vector<std::int64_t>& v) {
    return torch::from_blob(const_cast<std::int64_t*>(v.data()), {n}, i64);
  };
  torch::Tensor th = doubles(rows.theta, {static_cast<std::int64_t>(rows.theta.size())}).clone().set_requires_grad(true);
  const torch::Tensor q = th.index_select(0, indices(rows.charge_at));
  const torch::Tensor k = th.index_select(0, indices(rows.risk_at));
  const torch::Tensor q0 = th[rows.agent_charge_at];
  const torch::Tensor magnitude = -k * q0 * q * doubles(rows.scale, {n});
  const torch::Tensor force = torch::stack({magnitude * doubles(rows.cos_a, {n}), magnitude * doubles(rows.sin_a, {n})}, 1);
  const torch::Tensor field = torch::zeros({m, 2}, f64).index_add(0, indices(rows.example_of), force);
  // u(F) where asked for: tanh(|F|/s)/|F| scales F; the clamp keeps F = 0 differentiable.
  const torch::Tensor norm = field.pow(2).sum(1).clamp_min(1e-24).sqrt();
  const torch::Tensor use = doubles(rows.saturated, {m});
  const torch::Tensor factor = use * torch::tanh(norm / doubles(rows.saturation, {m})) / norm + (1.0 - use);
  const torch::Tensor output = field * factor.unsqueeze(1);
  const torch::Tensor loss = 0.5 * (output - doubles(rows.targets, {m, 2})).pow(2).sum(1).mean();
  loss.backward();
  out.loss = loss.item<double>();
  const torch::Tensor g = th.grad().contiguous();
  std::copy(g.data_ptr<double>(), g.data_ptr<double>() + rows.theta.size(), out.gradient.begin());
  return out;
}

}  // namespace coulomb::torch_module
