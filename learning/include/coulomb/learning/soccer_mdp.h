#pragma once
// The soccer MDP (thesis ch. 4, DESIGN §4 learner 1): ARPL worlds abstracted into a finite
// state set, Local decisions as actions. Every component is a decision-tree condition, so a
// learned policy can be written back as a readable XML subtree that decides exactly as the
// policy does:
//   owner  Me | Teammate | Opponent | Loose       (owner == ..., Loose = Free or Invisible)
//   zone   Attack (opp_goal <= SoFar) | Defence (own_goal <= SoFar, not Attack) | Midfield
//   ball   At (<= TooNear) | Near (<= Near) | Mid (<= SoFar) | Far (farther or unseen)
//   sector Ahead (|angle| < 30°) | Side (< 90°) | Behind (or unseen)
// 4 x 3 x 4 x 3 = 144 states. With the ball the actions are Shoot, Pass, Dribble, GotoGoal;
// without it GotoBall, Intercept, Support, MarkOpponent (the locals of the shipped tree that
// need no virtual point). The MDP acts for field players in the Attack and CounterAttack
// strategies; everything else stays with the tree.
#include <string>
#include <vector>

#include "coulomb/decision/tree.h"
#include "coulomb/learning/mdp.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/arpl_world.h"

namespace coulomb {

constexpr int kSoccerOwners = 4, kSoccerZones = 3, kSoccerBalls = 4, kSoccerSectors = 3;
constexpr int kSoccerStates = kSoccerOwners * kSoccerZones * kSoccerBalls * kSoccerSectors;

struct SoccerComponents {
  int owner{0}, zone{0}, ball{0}, sector{0};
};

class SoccerAbstraction {
 public:
  explicit SoccerAbstraction(const Theta& theta);  // std::invalid_argument if an action local is missing

  int state(const ArplWorld& world) const;
  static SoccerComponents components(int state);
  static std::string state_name(int state);  // "Me/Attack/At/Ahead": owner/zone/ball/sector
  // The condition text of each component value, in the tree's condition language.
  static const std::string& owner_test(int v);
  static const std::string& zone_test(int v);
  static const std::string& ball_test(int v);
  static const std::string& sector_test(int v);
  // Each component of a world: the index of its test that holds.
  static int owner_of(const ArplWorld& world);
  static int zone_of(const ArplWorld& world);
  static int ball_of(const ArplWorld& world);
  static int sector_of(const ArplWorld& world);

  const std::vector<std::string>& action_names() const { return names_; }
  int action_local(int action) const { return locals_[static_cast<std::size_t>(action)]; }
  int action_of_local(int local) const;  // -1 when that local is not an action
  bool available(int state, int action) const;  // with-ball actions only when owner == Me
  // The strategies the MDP acts in, as LocalOverride::strategies bits.
  std::uint32_t strategies() const { return strategies_; }

 private:
  std::vector<std::string> names_;
  std::vector<int> locals_;
  std::uint32_t strategies_{0};
};

// A policy (action per state, -1: leave it to the tree) as an <if> subtree: nested owner,
// zone, ball and sector tests with a <local> leaf per decided state; branches without a leaf
// are left out.
std::string policy_subtree(const SoccerAbstraction& abstraction, const std::vector<int>& policy, const std::string& comment);
// Writes `tree_path`'s tree with the subtree first in each MDP strategy's block to `out_path`,
// after checking that the result loads. Throws ConfigError.
void write_policy_tree(const std::string& tree_path, const std::string& out_path, const SoccerAbstraction& abstraction,
                       const std::vector<int>& policy, const std::string& comment, const Theta& theta);

// The MDP estimated from counted transitions, in the format of `coulomb mdp solve`.
std::string mdp_to_xml(const FiniteMdp& mdp);

}  // namespace coulomb
