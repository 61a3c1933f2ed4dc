#include "coulomb/env/play_frame.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "coulomb/env/simulation.h"
#include "coulomb/protocol/names.h"

namespace coulomb {

static_assert(kFrameRobots == kRobots, "a frame holds every robot of a match");

namespace {

constexpr std::array<const char*, kFoulCount> kFoulNames{"Pushing", "Carrying", "GoalAreaDefender", "GoalAreaAttacker",
                                                        "Encroachment"};
constexpr double kMetres = 1000.0, kSeconds = 10000.0;

void append_number(std::string& out, double v, int decimals) {
  char buf[48];
  // Non-finite values never reach a frame (quantize maps them to 0 and the match checks its
  // physics), so every number printed is a JSON number.
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, std::isfinite(v) ? v : 0.0);
  out.append(buf, static_cast<std::size_t>(n));
}
void append_int(std::string& out, long long v) { out += std::to_string(v); }

template <typename E>
E enum_named(const std::string& name, const char* what) {
  const std::optional<E> e = from_string<E>(name);
  if (!e) throw std::invalid_argument(std::string("unknown ") + what + " '" + name + "'");
  return *e;
}

Foul foul_named(const std::string& name) {
  for (int i = 0; i < kFoulCount; ++i)
    if (name == kFoulNames[static_cast<std::size_t>(i)]) return static_cast<Foul>(i);
  throw std::invalid_argument("unknown foul '" + name + "'");
}

int robot_index(const nlohmann::json& v, bool allow_none) {
  const int r = v.get<int>();
  if (r < (allow_none ? -1 : 0) || r >= kFrameRobots) throw std::invalid_argument("robot index out of range");
  return r;
}

double finite(const nlohmann::json& v) {
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw std::invalid_argument("a number is not finite");
  return d;
}

}  // namespace

const char* to_string(Foul foul) {
  const auto i = static_cast<std::size_t>(foul);
  return i < kFoulNames.size() ? kFoulNames[i] : "?";
}

double quantize(double value, double scale) {
  if (!std::isfinite(value)) return 0.0;
  return std::round(value * scale) / scale;
}

void quantize(PlayFrame& f) {
  f.t = quantize(f.t, kSeconds);
  for (double& b : f.ball) b = quantize(b, kMetres);
  for (RobotFrame& r : f.robots) {
    r.x = quantize(r.x, kMetres);
    r.y = quantize(r.y, kMetres);
    r.yaw = quantize(r.yaw, kMetres);
    r.vx = quantize(r.vx, kMetres);
    r.vy = quantize(r.vy, kMetres);
    r.wanted_speed = quantize(r.wanted_speed, kMetres);
  }
  for (RefereeCall& c : f.calls) {
    c.x = quantize(c.x, kMetres);
    c.y = quantize(c.y, kMetres);
    c.impulse = quantize(c.impulse, kMetres);
  }
}

void append_frame_json(const PlayFrame& f, std::string& out) {
  out += "\"t\":";
  append_number(out, f.t, 4);
  out += ",\"ball\":[";
  for (std::size_t i = 0; i < f.ball.size(); ++i) {
    if (i) out += ',';
    append_number(out, f.ball[i], 3);
  }
  out += "],\"score\":[";
  append_int(out, f.score[0]);
  out += ',';
  append_int(out, f.score[1]);
  out += "],\"half\":";
  append_int(out, f.half);
  out += ",\"play\":";
  out += f.playing ? '1' : '0';
  out += ",\"ref\":\"";
  out += to_string(f.last_command);
  out += "\",\"issued\":[";
  for (std::size_t i = 0; i < f.issued.size(); ++i) {
    if (i) out += ',';
    out += '"';
    out += to_string(f.issued[i]);
    out += '"';
  }
  out += "],\"holder\":";
  append_int(out, f.holder);
  out += ",\"touch\":";
  append_int(out, f.touch);
  out += ",\"kicker\":";
  append_int(out, f.kicker);
  out += ",\"contacts\":[";
  bool first = true;
  for (int a = 0; a < kFrameRobots; ++a)
    for (int b = a + 1; b < kFrameRobots; ++b)
      if ((f.contacts >> pair_index(a, b)) & 1u) {
        out += first ? "[" : ",[";
        first = false;
        append_int(out, a);
        out += ',';
        append_int(out, b);
        out += ']';
      }
  out += "],\"calls\":[";
  for (std::size_t i = 0; i < f.calls.size(); ++i) {
    const RefereeCall& c = f.calls[i];
    out += i ? ",{\"foul\":\"" : "{\"foul\":\"";
    out += to_string(c.foul);
    out += "\",\"offender\":";
    append_int(out, c.offender);
    out += ",\"victim\":";
    append_int(out, c.victim);
    out += ",\"at\":[";
    append_number(out, c.x, 3);
    out += ',';
    append_number(out, c.y, 3);
    out += "],\"restart\":\"";
    out += to_string(c.restart);
    out += "\",\"impulse\":";
    append_number(out, c.impulse, 3);
    out += '}';
  }
  out += ']';
  if (f.lost != 0) {
    out += ",\"lost\":[";
    bool first_lost = true;
    for (int r = 0; r < kFrameRobots; ++r)
      if ((f.lost >> r) & 1u) {
        if (!first_lost) out += ',';
        first_lost = false;
        append_int(out, r);
      }
    out += ']';
  }
  if (f.stations_lost != 0) {
    out += ",\"stations_lost\":[";
    for (int t = 0, n = 0; t < 2; ++t)
      if ((f.stations_lost >> t) & 1u) {
        if (n++ > 0) out += ',';
        append_int(out, t);
      }
    out += ']';
  }
}

void append_robot_json(const RobotFrame& r, std::string& out) {
  out += "\"x\":";
  append_number(out, r.x, 3);
  out += ",\"y\":";
  append_number(out, r.y, 3);
  out += ",\"yaw\":";
  append_number(out, r.yaw, 3);
  out += ",\"vx\":";
  append_number(out, r.vx, 3);
  out += ",\"vy\":";
  append_number(out, r.vy, 3);
  out += ",\"want\":";
  append_number(out, r.wanted_speed, 3);
}

PlayFrame parse_frame_json(const nlohmann::json& r) {
  PlayFrame f;
  f.t = finite(r.at("t"));
  const nlohmann::json& ball = r.at("ball");
  if (!ball.is_array() || ball.size() != f.ball.size()) throw std::invalid_argument("ball needs 6 numbers");
  for (std::size_t i = 0; i < f.ball.size(); ++i) f.ball[i] = finite(ball[i]);
  const nlohmann::json& score = r.at("score");
  if (!score.is_array() || score.size() != 2) throw std::invalid_argument("score needs 2 numbers");
  f.score = {score[0].get<int>(), score[1].get<int>()};
  f.half = r.at("half").get<int>();
  f.playing = r.at("play").get<int>() != 0;
  f.last_command = enum_named<RefereeCommand>(r.at("ref").get<std::string>(), "referee command");
  if (!r.at("issued").is_array()) throw std::invalid_argument("issued must be an array");
  for (const nlohmann::json& c : r.at("issued"))
    if (!f.issued.push_back(enum_named<RefereeCommand>(c.get<std::string>(), "referee command")))
      throw std::invalid_argument("too many issued commands");
  f.holder = robot_index(r.at("holder"), true);
  f.touch = robot_index(r.at("touch"), true);
  f.kicker = robot_index(r.at("kicker"), true);
  if (!r.at("contacts").is_array()) throw std::invalid_argument("contacts must be an array");
  for (const nlohmann::json& pair : r.at("contacts")) {
    if (!pair.is_array() || pair.size() != 2) throw std::invalid_argument("a contact is a pair of robots");
    const int a = robot_index(pair[0], false), b = robot_index(pair[1], false);
    if (a >= b) throw std::invalid_argument("a contact pair must be ordered");
    f.contacts |= std::uint64_t{1} << pair_index(a, b);
  }
  if (!r.at("calls").is_array()) throw std::invalid_argument("calls must be an array");
  for (const nlohmann::json& c : r.at("calls")) {
    RefereeCall call;
    call.foul = foul_named(c.at("foul").get<std::string>());
    call.offender = robot_index(c.at("offender"), true);
    call.victim = robot_index(c.at("victim"), true);
    const nlohmann::json& at = c.at("at");
    if (!at.is_array() || at.size() != 2) throw std::invalid_argument("a call's place is [x, y]");
    call.x = finite(at[0]);
    call.y = finite(at[1]);
    call.restart = enum_named<SetPiece>(c.at("restart").get<std::string>(), "restart");
    call.impulse = finite(c.at("impulse"));
    if (!f.calls.push_back(call)) throw std::invalid_argument("too many calls in one cycle");
  }
  if (r.contains("lost")) {
    if (!r.at("lost").is_array()) throw std::invalid_argument("lost must be an array");
    for (const nlohmann::json& robot : r.at("lost"))
      f.lost = static_cast<std::uint16_t>(f.lost | (1u << robot_index(robot, false)));
  }
  if (r.contains("stations_lost")) {
    if (!r.at("stations_lost").is_array() || r.at("stations_lost").size() > 2)
      throw std::invalid_argument("stations_lost must be an array of teams 0 and 1");
    for (const nlohmann::json& team : r.at("stations_lost")) {
      if (!team.is_number_integer() || team.get<long long>() < 0 || team.get<long long>() > 1)
        throw std::invalid_argument("stations_lost holds team indices 0 and 1");
      f.stations_lost = static_cast<std::uint8_t>(f.stations_lost | (1u << team.get<int>()));
    }
  }
  const nlohmann::json& robots = r.at("robots");
  if (!robots.is_array() || robots.size() != static_cast<std::size_t>(kFrameRobots))
    throw std::invalid_argument("robots needs 10 entries");
  for (int i = 0; i < kFrameRobots; ++i) {
    const nlohmann::json& x = robots[static_cast<std::size_t>(i)];
    RobotFrame& rf = f.robots[static_cast<std::size_t>(i)];
    rf.x = finite(x.at("x"));
    rf.y = finite(x.at("y"));
    rf.yaw = finite(x.at("yaw"));
    rf.vx = finite(x.at("vx"));
    rf.vy = finite(x.at("vy"));
    rf.wanted_speed = finite(x.at("want"));
  }
  return f;
}

}  // namespace coulomb
