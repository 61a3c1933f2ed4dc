#include "coulomb/learning/field_autograd.h"

#include <cmath>

#include "torch_module.h"

namespace coulomb {

Vec2 commanded_motion(const Vec2& field, double saturation) {
  const double n = field.norm();
  return n > 0.0 ? Vec2(field * (std::tanh(n / saturation) / n)) : Vec2(0.0, 0.0);
}

FieldLoss field_loss(const Theta& theta, const std::vector<FieldExample>& examples) {
  FieldLoss out;
  out.gradient.assign(theta.size(), 0.0);
  if (examples.empty()) return out;
  // One row per (example, object) term: which θ entries it reads and its fixed geometry; the
  // LibTorch module differentiates the sum (torch/field_loss_torch.cpp).
  torch_module::FieldRows rows;
  rows.theta = theta.values();
  rows.agent_charge_at = static_cast<std::int64_t>(theta.agent_charge_index());
  for (std::size_t e = 0; e < examples.size(); ++e) {
    const FieldExample& x = examples[e];
    const Vec2 target = x.saturation > 0.0 ? commanded_motion(x.target, x.saturation) : x.target;
    rows.targets.push_back(target.x());
    rows.targets.push_back(target.y());
    rows.saturation.push_back(x.saturation > 0.0 ? x.saturation : 1.0);
    rows.saturated.push_back(x.saturation > 0.0 ? 1.0 : 0.0);
    for (const FieldExample::Term& t : x.terms) {
      rows.charge_at.push_back(static_cast<std::int64_t>(theta.charge_index(x.local, VectorType::Move, t.kind)));
      rows.risk_at.push_back(static_cast<std::int64_t>(theta.risk_index(x.strategy, VectorType::Move)));
      rows.example_of.push_back(static_cast<std::int64_t>(e));
      rows.scale.push_back(x.bravity / (t.r * t.r));
      const double a = deg_to_rad(t.angle);
      rows.cos_a.push_back(std::cos(a));
      rows.sin_a.push_back(std::sin(a));
    }
  }
  if (rows.charge_at.empty()) return out;  // no object acted on any example: nothing depends on θ
  torch_module::FieldGradient g = torch_module::api().field_loss(rows);
  out.loss = g.loss;
  out.gradient = std::move(g.gradient);
  return out;
}

}  // namespace coulomb
