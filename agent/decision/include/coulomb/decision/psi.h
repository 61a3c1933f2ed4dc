#pragma once
// ψ (eq. 2.3): F_T = ψ(F_move, F_kick), a parameterised selection whose parameters live in θ.
//   - atomic decisions that never kick (Move, MoveNHandleOn, Rotate) take F_move; Stop takes 0;
//   - MoveNKick / Kick need the ball in my possession, else F_move;
//   - MoveNKick kicks only if |F_kick| >= kick_ratio * |F_move| (Kick skips this test);
//   - the cone of cone_half_angle either side of F_kick must hold no opponent or obstacle
//     nearer than cone_clearance;
//   - then F_T = F_kick; the kicker fires once the robot faces it within aim_tolerance, with
//     power |F_kick| / kick_full, capped at 1;
//   - Kick within 3 m of the own goal with the goal more than 110° behind: a clearance, at
//     once, straight ahead, full power (unless straight ahead runs the ball into the goal);
//     lobbed over the nearest robot of either team within 3 m in its way, and not taken when
//     no lob clears that robot;
//   - never toward the own goal (within 35° of it, nearer than 9 m, or along a path from the
//     ball that enters its mouth: own_goal_guard.h): the robot turns with the ball to the
//     nearest direction that does not, and clears there (ClearedWide);
//   - a kick within 12° of the tree's virtual point is a pass: the power that brings the ball
//     there at the kicker model's pass arrival speed; a kick into the opponent goal's mouth is
//     a shot: at least the power that reaches the line at its shot arrival speed;
//   - a cone closed by an opponent on a shot at the opponent goal is lobbed over when a
//     ballistic flight clears that opponent and comes down under the bar (lob.h);
//   - a field player's choice points (psi_choice.h: MoveNKick or Kick with the ball, the own
//     goal 4 m away or more, F_kick not toward it) have a ψ state; where θ holds a learned
//     choice for it, Move keeps the ball on F_move and Kick skips both tests (the kicker still
//     fires only once aimed): lobbed when a lob clears the blocker, else flat into the closed
//     cone. A learner explores by changing its robots' θ choices.
#include "coulomb/decision/lob.h"
#include "coulomb/params/psi_choice.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/world/fields.h"

namespace coulomb {

struct PsiResult {
  VectorType chosen{VectorType::Move};
  PsiReason reason{PsiReason::Stopped};
  Vec2 decision_vector{0.0, 0.0};
  bool kick{false};
  double kick_power{0.0};
  double kick_elevation_deg{0.0};  // 0: a flat kick
  int blocking_slot{-1};  // the object that closed the cone, for explanations
  int choice_state{-1};   // the ψ state of a choice point (psi_choice.h), -1 elsewhere
  PsiChoice choice{PsiChoice::Rule};  // what decided there: ψ's tests (Rule) or a learned choice
};

// The ψ state (psi_choice.h) when this cycle is one of ψ's choice points, else -1.
int psi_state_of(AtomicDecision atomic, const FieldSet& fields, const ArplWorld& world, const Theta& theta);

PsiResult select_vector(AtomicDecision atomic, const FieldSet& fields, const ArplWorld& world, const Theta& theta,
                        const KickerModel& lob = {});

}  // namespace coulomb
