#pragma once
// One agent cycle of play as the replay log records it and `coulomb stats` reads it: ball,
// robots, touches, contacts, the referee's commands and calls. Values are quantised to the
// log's precision (0.1 ms, 1 mm, 1 mm/s, 1 mrad) when the frame is made, so statistics computed
// during the match and from its log are the same numbers. This file owns both directions of
// the frame's JSON form.
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

constexpr int kFrameRobots = 10;  // two teams of kPlayersPerTeam

// What the referee calls (MSL Rules, Law 12 and the league's own rules; configs/README.md).
enum class Foul : std::uint8_t {
  Pushing,            // moved into an opponent hard enough to displace it
  Carrying,           // held the ball over more than the dribbling limit
  GoalAreaDefender,   // a second defender inside its own goal area
  GoalAreaAttacker,   // an attacker inside the opponent goal area
  Encroachment,       // inside the restart distance after the set-up time
  Count
};
constexpr int kFoulCount = static_cast<int>(Foul::Count);
const char* to_string(Foul foul);

// One call: who offended, where, and the restart it gives to the other team.
struct RefereeCall {
  Foul foul{Foul::Pushing};
  int offender{-1};  // robot index
  int victim{-1};    // robot index, -1 when none
  double x{0.0}, y{0.0};
  SetPiece restart{SetPiece::FreeKick};
  double impulse{0.0};  // N s of the push, for Pushing
};

struct RobotFrame {
  double x{0.0}, y{0.0}, yaw{0.0};
  double vx{0.0}, vy{0.0};
  double wanted_speed{0.0};  // what the agent commanded, m/s (stuck robots want to move)
};

struct PlayFrame {
  double t{0.0};
  std::array<double, 6> ball{};  // x, y, z, vx, vy, vz
  std::array<int, 2> score{};
  int half{0};
  bool playing{false};
  RefereeCommand last_command{RefereeCommand::Stop};
  BoundedVector<RefereeCommand, 8> issued;
  int holder{-1};   // robot whose handler holds the ball
  int touch{-1};    // robot that touched the ball last during this cycle
  int kicker{-1};   // robot whose kick left this cycle
  std::uint64_t contacts{0};  // bit pair_index(a, b): robots a and b in contact at the cycle's end
  BoundedVector<RefereeCall, 4> calls;
  // Bit r: robot r's command for this cycle was lost (a robot in another process that did not
  // answer by the deadline, coulomb serve); logged as "lost" only when there is one.
  std::uint16_t lost{0};
  // Bit t: team t's base station did not answer this cycle by the deadline (a station in
  // another process, coulomb serve): what it sent is lost; logged as "stations_lost".
  std::uint8_t stations_lost{0};
  std::array<RobotFrame, kFrameRobots> robots{};
};

constexpr int pair_index(int a, int b) {
  // a < b; 45 pairs of 10 robots.
  return a * (2 * kFrameRobots - a - 1) / 2 + (b - a - 1);
}

// Rounds to the log's precision: the nearest double to k / scale, exactly what reading the
// printed decimal gives back.
double quantize(double value, double scale);
void quantize(PlayFrame& frame);

// Appends the frame's fields (no braces, no robots) to a JSON object being written.
void append_frame_json(const PlayFrame& frame, std::string& out);
// Appends one robot's fields (no braces) to the robot's JSON object.
void append_robot_json(const RobotFrame& robot, std::string& out);
// Reads a frame back from a replay record; throws nlohmann::json::exception or
// std::invalid_argument when a field is missing or malformed.
PlayFrame parse_frame_json(const nlohmann::json& record);

}  // namespace coulomb
