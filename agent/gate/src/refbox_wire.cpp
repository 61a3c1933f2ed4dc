#include "coulomb/gate/refbox_wire.h"

#include <array>
#include <cmath>
#include <cstring>

// Header-only (Debian's nlohmann-json3-dev): nothing more for a robot to install. Its parser
// is iterative and its values are freed without recursion, so a deeply nested message costs
// memory within the message's bound, not stack.
#include <nlohmann/json.hpp>

namespace coulomb {
namespace {

constexpr std::array<const char*, kRefboxCommandCount> kNames{
    "STOP",         "START",       "WELCOME",     "RESET",    "TESTMODE_ON",         "TESTMODE_OFF",
    "YELLOW_CARD",  "RED_CARD",    "DOUBLE_YELLOW", "FIRST_HALF", "SECOND_HALF",      "FIRST_HALF_OVERTIME",
    "SECOND_HALF_OVERTIME", "HALF_TIME", "END_PART", "END_GAME", "GAMEOVER",           "PARK",
    "GOAL",         "SUBGOAL",     "KICKOFF",     "FREEKICK", "GOALKICK",            "THROWIN",
    "CORNER",       "PENALTY",     "DROP_BALL",   "REPAIR",   "SUBSTITUTION"};

double finite(double v) { return std::isfinite(v) ? v : 0.0; }

RefereeCommand for_team(TeamColor team, RefereeCommand magenta, RefereeCommand cyan) {
  return team == TeamColor::Magenta ? magenta : cyan;
}

}  // namespace

const char* refbox_command_name(RefboxCommand c) { return kNames[static_cast<std::size_t>(c)]; }

std::optional<RefboxCommand> refbox_command_from_name(const std::string& name) {
  for (int i = 0; i < kRefboxCommandCount; ++i)
    if (name == kNames[static_cast<std::size_t>(i)]) return static_cast<RefboxCommand>(i);
  return std::nullopt;
}

std::optional<RefboxMessage> parse_refbox_message(const std::string& text, RefboxParseError& error) {
  error = RefboxParseError::None;
  if (text.size() > kMaxRefboxMessage) {
    error = RefboxParseError::NotJson;
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    error = RefboxParseError::NotJson;
    return std::nullopt;
  }
  const auto command = j.find("command");
  if (command == j.end() || !command->is_string()) {
    error = RefboxParseError::NoCommand;
    return std::nullopt;
  }
  RefboxMessage m;
  const std::optional<RefboxCommand> c = refbox_command_from_name(command->get<std::string>());
  if (!c) {
    error = RefboxParseError::UnknownCommand;
    return std::nullopt;
  }
  m.command = *c;
  if (const auto team = j.find("targetTeam"); team != j.end()) {
    if (!team->is_string() || team->get_ref<const std::string&>().size() > 64) {
      error = RefboxParseError::BadField;
      return std::nullopt;
    }
    m.target_team = team->get<std::string>();
  }
  if (const auto robot = j.find("robotID"); robot != j.end()) {
    if (!robot->is_number_integer() || robot->get<long long>() < 0 || robot->get<long long>() > 255) {
      error = RefboxParseError::BadField;
      return std::nullopt;
    }
    m.robot_id = static_cast<int>(robot->get<long long>());
  }
  return m;
}

std::optional<RefereeCommand> to_referee_command(const RefboxMessage& m, TeamColor color, const std::string& own_address) {
  const TeamColor other = color == TeamColor::Magenta ? TeamColor::Cyan : TeamColor::Magenta;
  const TeamColor team = m.target_team == own_address ? color : other;
  switch (m.command) {
    case RefboxCommand::Stop: return RefereeCommand::Stop;
    case RefboxCommand::Start: return RefereeCommand::Start;
    case RefboxCommand::Park: return RefereeCommand::Halt;
    case RefboxCommand::FirstHalf:
    case RefboxCommand::FirstHalfOvertime: return RefereeCommand::FirstHalf;
    case RefboxCommand::SecondHalf:
    case RefboxCommand::SecondHalfOvertime: return RefereeCommand::SecondHalf;
    case RefboxCommand::HalfTime:
    case RefboxCommand::EndPart: return RefereeCommand::HalfTime;
    case RefboxCommand::EndGame:
    case RefboxCommand::GameOver: return RefereeCommand::EndGame;
    case RefboxCommand::Reset: return RefereeCommand::Restart;
    case RefboxCommand::DropBall: return RefereeCommand::DroppedBall;
    case RefboxCommand::Goal: return for_team(team, RefereeCommand::GoalMagenta, RefereeCommand::GoalCyan);
    case RefboxCommand::SubGoal: return for_team(team, RefereeCommand::SubGoalMagenta, RefereeCommand::SubGoalCyan);
    case RefboxCommand::KickOff: return for_team(team, RefereeCommand::KickOffMagenta, RefereeCommand::KickOffCyan);
    case RefboxCommand::FreeKick: return for_team(team, RefereeCommand::FreeKickMagenta, RefereeCommand::FreeKickCyan);
    case RefboxCommand::GoalKick: return for_team(team, RefereeCommand::GoalKickMagenta, RefereeCommand::GoalKickCyan);
    case RefboxCommand::ThrowIn: return for_team(team, RefereeCommand::ThrowinMagenta, RefereeCommand::ThrowinCyan);
    case RefboxCommand::Corner: return for_team(team, RefereeCommand::CornerMagenta, RefereeCommand::CornerCyan);
    case RefboxCommand::Penalty: return for_team(team, RefereeCommand::PenaltyMagenta, RefereeCommand::PenaltyCyan);
    case RefboxCommand::Welcome:
    case RefboxCommand::TestModeOn:
    case RefboxCommand::TestModeOff:
    case RefboxCommand::YellowCard:
    case RefboxCommand::RedCard:
    case RefboxCommand::DoubleYellow:
    case RefboxCommand::Repair:
    case RefboxCommand::Substitution:
    case RefboxCommand::Count: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<RefboxMessage> to_refbox_message(RefereeCommand c, const std::string& magenta_address,
                                               const std::string& cyan_address) {
  const auto message = [](RefboxCommand command, const std::string& team = "") {
    RefboxMessage m;
    m.command = command;
    m.target_team = team;
    return std::optional<RefboxMessage>(m);
  };
  const std::string& m = magenta_address;
  const std::string& y = cyan_address;
  switch (c) {
    case RefereeCommand::Stop: return message(RefboxCommand::Stop);
    case RefereeCommand::Start: return message(RefboxCommand::Start);
    case RefereeCommand::Halt: return message(RefboxCommand::Park);
    case RefereeCommand::FirstHalf: return message(RefboxCommand::FirstHalf);
    case RefereeCommand::HalfTime: return message(RefboxCommand::HalfTime);
    case RefereeCommand::SecondHalf: return message(RefboxCommand::SecondHalf);
    case RefereeCommand::EndGame: return message(RefboxCommand::EndGame);
    case RefereeCommand::Restart: return message(RefboxCommand::Reset);
    case RefereeCommand::DroppedBall: return message(RefboxCommand::DropBall);
    case RefereeCommand::GoalMagenta: return message(RefboxCommand::Goal, m);
    case RefereeCommand::GoalCyan: return message(RefboxCommand::Goal, y);
    case RefereeCommand::SubGoalMagenta: return message(RefboxCommand::SubGoal, m);
    case RefereeCommand::SubGoalCyan: return message(RefboxCommand::SubGoal, y);
    case RefereeCommand::KickOffMagenta: return message(RefboxCommand::KickOff, m);
    case RefereeCommand::KickOffCyan: return message(RefboxCommand::KickOff, y);
    case RefereeCommand::FreeKickMagenta: return message(RefboxCommand::FreeKick, m);
    case RefereeCommand::FreeKickCyan: return message(RefboxCommand::FreeKick, y);
    case RefereeCommand::GoalKickMagenta: return message(RefboxCommand::GoalKick, m);
    case RefereeCommand::GoalKickCyan: return message(RefboxCommand::GoalKick, y);
    case RefereeCommand::ThrowinMagenta: return message(RefboxCommand::ThrowIn, m);
    case RefereeCommand::ThrowinCyan: return message(RefboxCommand::ThrowIn, y);
    case RefereeCommand::CornerMagenta: return message(RefboxCommand::Corner, m);
    case RefereeCommand::CornerCyan: return message(RefboxCommand::Corner, y);
    case RefereeCommand::PenaltyMagenta: return message(RefboxCommand::Penalty, m);
    case RefereeCommand::PenaltyCyan: return message(RefboxCommand::Penalty, y);
    case RefereeCommand::Ready:
    case RefereeCommand::Cancel:
    case RefereeCommand::Dummy:
    case RefereeCommand::Count: return std::nullopt;
  }
  return std::nullopt;
}

std::string encode_refbox_message(const RefboxMessage& m) {
  nlohmann::json j;
  j["command"] = refbox_command_name(m.command);
  j["targetTeam"] = m.target_team;
  if (m.robot_id) j["robotID"] = *m.robot_id;
  std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  text.push_back('\0');
  return text;
}

void RefboxFramer::feed(const char* data, std::size_t size, std::vector<std::string>& out) {
  for (std::size_t i = 0; i < size;) {
    const void* hit = std::memchr(data + i, '\0', size - i);
    const std::size_t end = hit != nullptr ? static_cast<std::size_t>(static_cast<const char*>(hit) - data) : size;
    if (!skipping_) {
      pending_.append(data + i, end - i);
      if (pending_.size() > kMaxRefboxMessage) {
        ++oversize_;
        pending_.clear();
        skipping_ = true;
      }
    }
    if (hit == nullptr) break;
    if (!skipping_ && !pending_.empty()) out.push_back(pending_);
    pending_.clear();
    skipping_ = false;
    i = end + 1;
  }
}

void RefboxFramer::reset() {
  pending_.clear();
  skipping_ = false;
}

std::string encode_worldstate(const RefboxWorldState& w) {
  nlohmann::json j;
  j["type"] = "worldstate";
  j["ageMs"] = w.age_ms;
  j["teamName"] = w.team_name;
  j["intention"] = w.intention;
  j["robots"] = nlohmann::json::array();
  for (const RefboxRobotState& r : w.robots)
    j["robots"].push_back({{"id", r.id},
                           {"pose", {finite(r.x), finite(r.y), finite(r.yaw)}},
                           {"velocity", {finite(r.vx), finite(r.vy), finite(r.yaw_rate)}},
                           {"ballEngaged", r.ball_engaged ? 1 : 0}});
  j["balls"] = nlohmann::json::array();
  for (const RefboxBallState& b : w.balls)
    j["balls"].push_back({{"position", {finite(b.x), finite(b.y), finite(b.z)}},
                          {"velocity", {finite(b.vx), finite(b.vy), finite(b.vz)}},
                          {"confidence", finite(b.confidence)}});
  j["obstacles"] = nlohmann::json::array();
  for (const RefboxObstacleState& o : w.obstacles)
    j["obstacles"].push_back({{"position", {finite(o.x), finite(o.y)}},
                              {"velocity", {finite(o.vx), finite(o.vy)}},
                              {"radius", finite(o.radius)},
                              {"confidence", finite(o.confidence)}});
  // Team names are the team's own text: dumped with invalid UTF-8 replaced, never thrown on.
  std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  text.push_back('\0');
  return text;
}

}  // namespace coulomb
