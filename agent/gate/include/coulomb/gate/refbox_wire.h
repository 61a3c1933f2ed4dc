#pragma once
// The MSL referee box's base-station protocol (RoboCup-MSL/RefBox, mslrb2015), as the base
// station (the team's coach) speaks it over TCP, port 28098 by default:
//   box -> team   {"command":"KICKOFF","targetTeam":"224.16.32.74","robotID":2}\0
//   team -> box   {"type":"worldstate","ageMs":..,"teamName":..,"intention":..,
//                  "robots":[..],"balls":[..],"obstacles":[..]}\0
// Each message is one JSON object terminated by '\0'. TCP splits and joins them freely, so
// the framer reassembles them from any cut of the byte stream; a message that grows past
// kMaxRefboxMessage characters without its terminator is dropped whole (the box does the same
// with a team's worldstate).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/protocol/referee.h"

namespace coulomb {

constexpr std::uint16_t kRefboxDefaultPort = 28098;
constexpr std::size_t kMaxRefboxMessage = 100000;

// Every command the box sends, in the box's spelling (refbox_command_name).
enum class RefboxCommand : std::uint8_t {
  Stop,
  Start,
  Welcome,
  Reset,
  TestModeOn,
  TestModeOff,
  YellowCard,
  RedCard,
  DoubleYellow,
  FirstHalf,
  SecondHalf,
  FirstHalfOvertime,
  SecondHalfOvertime,
  HalfTime,
  EndPart,
  EndGame,
  GameOver,
  Park,
  Goal,
  SubGoal,
  KickOff,
  FreeKick,
  GoalKick,
  ThrowIn,
  Corner,
  Penalty,
  DropBall,
  Repair,
  Substitution,
  Count
};
constexpr int kRefboxCommandCount = static_cast<int>(RefboxCommand::Count);

const char* refbox_command_name(RefboxCommand c);  // "KICKOFF", "DROP_BALL", ...
std::optional<RefboxCommand> refbox_command_from_name(const std::string& name);

struct RefboxMessage {
  RefboxCommand command{RefboxCommand::Stop};
  std::string target_team;  // the team's address as the box knows it; empty: both teams
  std::optional<int> robot_id;
};

enum class RefboxParseError : std::uint8_t { None, NotJson, NoCommand, UnknownCommand, BadField };

// One message's text (without its terminator) -> the message, or the reason it is refused.
std::optional<RefboxMessage> parse_refbox_message(const std::string& text, RefboxParseError& error);

// The thesis's referee command for a team with `color` whose address is `own_address`: team
// commands (KICKOFF, GOAL, ...) name their team by address; a command with no equivalent
// (cards, WELCOME, test mode, repair, substitution) has none. The overtime halves are halves,
// END_PART ends one (half time), GAMEOVER and END_GAME end the game, PARK halts the robots.
std::optional<RefereeCommand> to_referee_command(const RefboxMessage& m, TeamColor color, const std::string& own_address);

// The box's side of to_referee_command: the message a box sends for the thesis's command,
// team commands addressed to `magenta_address` or `cyan_address` (to_referee_command of it is
// the command again, at either team's station). Ready, Cancel and Dummy have no box command.
std::optional<RefboxMessage> to_refbox_message(RefereeCommand c, const std::string& magenta_address,
                                               const std::string& cyan_address);
// The message as the box writes it, terminator included: {"command":..,"targetTeam":..[,"robotID":..]}.
std::string encode_refbox_message(const RefboxMessage& m);

// Reassembles '\0'-terminated messages from TCP reads.
class RefboxFramer {
 public:
  // Appends `size` bytes; every message they complete goes to `out`.
  void feed(const char* data, std::size_t size, std::vector<std::string>& out);
  void reset();
  // Messages dropped as oversize since the last call.
  int take_oversize() {
    const int n = oversize_;
    oversize_ = 0;
    return n;
  }

 private:
  std::string pending_;
  bool skipping_{false};  // inside a message already dropped as oversize: until its terminator
  int oversize_{0};
};

// What the base station reports to the box (positions in metres, field frame).
struct RefboxRobotState {
  int id{0};
  double x{0.0}, y{0.0}, yaw{0.0};
  double vx{0.0}, vy{0.0}, yaw_rate{0.0};
  bool ball_engaged{false};
};
struct RefboxBallState {
  double x{0.0}, y{0.0}, z{0.0};
  double vx{0.0}, vy{0.0}, vz{0.0};
  double confidence{0.0};
};
struct RefboxObstacleState {
  double x{0.0}, y{0.0}, vx{0.0}, vy{0.0}, radius{0.25}, confidence{0.0};
};
struct RefboxWorldState {
  int age_ms{0};
  std::string team_name;
  std::string intention;
  std::vector<RefboxRobotState> robots;
  std::vector<RefboxBallState> balls;
  std::vector<RefboxObstacleState> obstacles;
};

// The worldstate message, terminator included; non-finite numbers are sent as 0.
std::string encode_worldstate(const RefboxWorldState& w);

}  // namespace coulomb
