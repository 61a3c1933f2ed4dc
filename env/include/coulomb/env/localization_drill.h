#pragma once
// The three tasks of thesis §3.2 (fig. 3.3): one robot alone on the MuJoCo field, its agent
// stack with the drill team's tree (configs/teams/localization-drills.xml) and one of the four
// world models. The same seed gives every method the same start, ball path, target, camera
// noise generator and landmark occlusions.
#include <cstdint>
#include <string>
#include <vector>

#include "coulomb/env/scene_config.h"
#include "coulomb/params/team_file.h"
#include "coulomb/protocol/localization.h"
#include "coulomb/protocol/observation.h"
#include "coulomb/protocol/prediction.h"

namespace coulomb {

enum class DrillTask : std::uint8_t { FollowBall, DribbleToGoal, GoToPosition, Count };
constexpr int kDrillTaskCount = static_cast<int>(DrillTask::Count);
const char* to_string(DrillTask task);  // "follow-ball", "dribble-to-goal", "go-to-position"

// The success criteria (results/thesis/fig3.3/README.md states them).
struct DrillCriteria {
  // Follow the ball: for `follow_seconds`, a ball on a scripted 1:2 Lissajous path (1.4 m/s on average); after
  // `follow_settle` s the robot's centre stays within `follow_radius` of the ball in at least
  // `follow_share` of the cycles. Error: the mean distance after the settling time.
  double follow_seconds{30.0}, follow_settle{10.0}, follow_radius{1.0}, follow_share{0.8};
  // Dribble to the goal: from the own half, ball in the handler, the ball within
  // `dribble_radius` of the opponent goal's centre within `dribble_seconds`, never lost.
  // Error: the seconds it took (`dribble_seconds` for a failure): every robot that keeps the
  // goal's direction gets there, a lost one gets there late.
  double dribble_seconds{15.0}, dribble_radius{1.5};
  // Go to a position: a random field point at least 3 m from the start; the robot's centre
  // within `position_radius` of it after `position_seconds`. Error: that final distance.
  double position_seconds{20.0}, position_radius{0.3};
};

struct DrillConfig {
  SceneConfig scene;
  TeamFile team;  // the drill team: its tree holds one strategy per task
  DrillTask task{DrillTask::FollowBall};
  Localization localization{Localization::Arpl};
  // Each landmark (goal post, line, corner, centre mark) is hidden this share of the time, in
  // spells of `hidden_seconds` on average: a robot or a referee standing in front of it.
  double landmark_dropout{0.0};
  double hidden_seconds{1.0};
  std::uint64_t seed{1};
  DrillCriteria criteria;
};

struct DrillResult {
  bool success{false};
  double error{0.0};           // m (follow, position) or s (dribble), as the task defines it
  double seconds{0.0};         // drill time played (a dribble ends at the goal)
  double decision_ready{0.0};  // share of cycles whose world knew what the task's tree reads
  double posed{0.0};           // share of cycles with a valid absolute pose (0 under ARPL)
  double pose_error{-1.0};     // mean m between the absolute pose and the truth, over the posed cycles (-1: ARPL, no pose)
  double heading_error{-1.0};  // mean degrees, likewise
  bool ball_lost{false};       // dribble: the handler lost the ball
  std::int64_t cycles{0};
};

// One cycle's input to the World Model layer, as fig. 3.4 replays it into every method.
struct WorldModelInput {
  Observation observation;
  Prediction prediction;
};

// `record`, when given, receives every cycle's World Model input.
DrillResult run_drill(const DrillConfig& config, std::vector<WorldModelInput>* record = nullptr);

}  // namespace coulomb
