#pragma once
// The counterfactual decision audit (thesis fig. 6.2, judged by the simulation instead of by
// eye): a robot's Local decision at one cycle is replayed against every other Local decision
// its strategy block can take, each played from a branch of the whole match state.
//
// A forced alternative replaces the tree's decision for as long as the tree keeps that
// decision (LocalOverride::while_tree_picks), at most the horizon: forcing the decision the
// tree took changes nothing, so that branch is the match itself, byte for byte. Its value is
// the team's primary reinforcement (primary_reinforcement.h) over the horizon, the mean over
// noise seeds that every alternative shares (seed 0: the match's own generators). The best
// alternative is picked on those seeds and its regret measured on fresh ones.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/env/match.h"

namespace coulomb {

enum class Verdict { Best, Acceptable, Poor };
const char* verdict_name(Verdict v);

struct AuditSettings {
  double horizon{3.0};  // s of play after the decision
  int noise_seeds{3};   // the first is the match's own noise
  double margin{0.01};  // a decision this close to the best alternative's value is acceptable
  std::uint64_t seed{1};  // draws the decisions and the other noise seeds
};

// One sampled decision: robot `robot` (a field player of the home team) in the cycle after
// `cycle` cycles of match `match` have been played.
struct DecisionSample {
  int match{0};
  std::int64_t cycle{0};
  int robot{0};
};

struct AlternativeValue {
  int local{0};
  std::vector<double> values;  // per noise seed
  double mean{0.0};
};

struct JudgedDecision {
  DecisionSample at;
  double t{0.0};  // match clock at the decision
  int strategy{0};
  int taken{0};   // the local the tree took
  int best{0};    // the alternative of the highest mean value
  std::vector<AlternativeValue> alternatives;  // in local index order, the taken one among them
  // When an alternative beat the tree's decision on the noise seeds, both are played again on
  // as many fresh seeds (the pick of the best is lucky on its own seeds): their values there.
  std::vector<double> confirm_best, confirm_taken;
  double regret{0.0};  // the mean of confirm_best - confirm_taken, at least 0; 0 when the tree's decision was the best
  // Its standard error from those differences (NaN without two of them): a regret within about
  // two of these may be the noise's, not the decision's.
  double regret_error{0.0};
  Verdict verdict{Verdict::Best};
};

// The cycles of one match at which its home field players decide in play with at least the
// horizon still to play: the population decisions are drawn from.
std::vector<std::int64_t> decision_cycles(const MatchConfig& match, double horizon);

// `count` distinct (match, cycle, field player) decisions drawn uniformly from the matches'
// decision cycles, sorted by match and cycle. Fewer when there are fewer.
std::vector<DecisionSample> sample_decisions(const std::vector<std::vector<std::int64_t>>& cycles, int count,
                                             std::uint64_t seed);

// The locals `strategy`'s block can take (every leaf under it), in index order.
std::vector<int> strategy_alternatives(const DecisionTree& tree, int strategy);

// Plays `horizon_cycles` cycles of a branch of `at` with `local` forced on `robot` in place of
// `taken` while the tree keeps `taken` in `strategy`; the home team's primary reinforcement.
// `log_path` (optional) records the branch's replay log.
double play_alternative(const Match& at, int robot, int strategy, int taken, int local, std::optional<std::uint64_t> noise,
                        int horizon_cycles, const std::string& log_path = "");

// What the poor decisions' replays are written as: the branch logs of the taken and the best
// alternative (on the match's own noise). Called for each poor decision while its state is at hand.
using PoorDecisionHook = std::function<void(const Match& at, const JudgedDecision& decision, int horizon_cycles)>;

// Judges the samples of one match (all of the same `match` index, sorted by cycle), playing
// the match once and branching at each.
std::vector<JudgedDecision> judge_match(const MatchConfig& match, const std::vector<DecisionSample>& samples,
                                        const AuditSettings& settings, const PoorDecisionHook& on_poor = {});

}  // namespace coulomb
