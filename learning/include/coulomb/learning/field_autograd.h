#pragma once
// Eq. 2.2 as a differentiable function of θ (LibTorch autograd), for the coach-supervised
// error-correction learner: F_move(θ) = -k_move(strategy) * b * Σ_i q0 q_i(local, kind_i) / r_i²
// (cos θ_i, sin θ_i), with the objects' distances and angles as the agent saw them that cycle.
// LibTorch stays in the module torch_module.h describes, loaded on first use.
#include <vector>

#include "coulomb/core/angle.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/object_kind.h"

namespace coulomb {

struct FieldExample {
  struct Term {
    ObjectKind kind{ObjectKind::Ball};
    double r{1.0};      // the clamped parametric distance the agent used
    double angle{0.0};  // degrees, agent frame
  };
  int local{0};
  int strategy{0};
  double bravity{1.0};  // the coach's BravityCoeff on the move vector
  std::vector<Term> terms;
  Vec2 target{0.0, 0.0};  // the teacher's F_move
  // 0: the error is taken on the field vectors themselves. s > 0: on the motion they command,
  // through ψ's speed law u(F) = tanh(|F| / s) F / |F| applied to both F_move and the target, so
  // that one object a hand's breadth away (1/r²) cannot swamp a batch.
  double saturation{0.0};
};

// u(F) = tanh(|F| / s) F / |F| (0 at F = 0): the commanded velocity as a fraction of top speed.
Vec2 commanded_motion(const Vec2& field, double saturation);

struct FieldLoss {
  double loss{0.0};               // mean over examples of ½‖F_move(θ) − target‖² (or of u(·))
  std::vector<double> gradient;   // d loss / d θ_i for every entry of θ
};

FieldLoss field_loss(const Theta& theta, const std::vector<FieldExample>& examples);

}  // namespace coulomb
