#include "match_command.h"

#include <cstdio>
#include <sstream>

#include "coulomb/protocol/names.h"

namespace coulomb {

MatchConfig match_config(const MatchOptions& o) {
  MatchConfig c;
  c.home = load_team_file(o.home);
  c.away = load_team_file(o.away);
  c.scene = load_scene_config(o.scene);
  // Both trees must load before the match starts: AgentStack loads them, but a broken
  // tree should fail here with its file and line, not after the scene is built.
  load_tree(c.home.tree_path, c.home.theta);
  load_tree(c.away.tree_path, c.away.theta);
  c.seed = o.seed;
  c.minutes = o.minutes;
  c.log_path = o.log;
  for (const std::string& f : o.faults) c.faults.push_back(parse_fault(f));
  return c;
}

std::string format_result(const MatchResult& r) {
  std::ostringstream out;
  char buf[256];
  const TeamStats &h = r.teams[0], &a = r.teams[1];
  std::snprintf(buf, sizeof buf, "%s %d : %d %s   (%.0f s simulated, %lld cycles)\n", h.name.c_str(), h.goals, a.goals,
                a.name.c_str(), r.seconds, static_cast<long long>(r.cycles));
  out << buf;
  const double total = h.possession + a.possession;
  std::snprintf(buf, sizeof buf, "%-22s %12s %12s\n", "", h.name.c_str(), a.name.c_str());
  out << buf;
  auto row = [&](const char* name, double x, double y, const char* fmt) {
    char line[160], vx[40], vy[40];
    std::snprintf(vx, sizeof vx, fmt, x);
    std::snprintf(vy, sizeof vy, fmt, y);
    std::snprintf(line, sizeof line, "%-22s %12s %12s\n", name, vx, vy);
    out << line;
  };
  row("possession %", total > 0 ? 100 * h.possession / total : 0, total > 0 ? 100 * a.possession / total : 0, "%.1f");
  row("goals", h.goals, a.goals, "%.0f");
  row("shots on goal", h.shots, a.shots, "%.0f");
  row("kicks", h.kicks, a.kicks, "%.0f");
  for (int p = 1; p < 8; ++p) {
    if (static_cast<SetPiece>(p) == SetPiece::DroppedBall) continue;
    const std::string name = std::string("set pieces: ") + to_string(static_cast<SetPiece>(p));
    row(name.c_str(), h.set_pieces[static_cast<std::size_t>(p)], a.set_pieces[static_cast<std::size_t>(p)], "%.0f");
  }
  row("faults reported", static_cast<double>(h.faults), static_cast<double>(a.faults), "%.0f");
  // The breakdown, only the rows that are not 0 for both teams.
  auto breakdown = [&](const std::string& prefix, const auto& home, const auto& away, auto name_of) {
    for (std::size_t i = 0; i < home.size(); ++i)
      if (home[i] + away[i] > 0) row((prefix + name_of(i)).c_str(), static_cast<double>(home[i]), static_cast<double>(away[i]), "%.0f");
  };
  breakdown("  ", h.faults_by_kind, a.faults_by_kind, [](std::size_t i) { return std::string(to_string(static_cast<FaultKind>(i))); });
  breakdown("  on ", h.faults_by_channel, a.faults_by_channel, [](std::size_t i) { return std::string(to_string(static_cast<Channel>(i))); });
  if (!r.remote)
    breakdown("exceptions in ", h.exceptions_by_layer, a.exceptions_by_layer,
              [](std::size_t i) { return std::string(to_string(static_cast<LayerId>(i))); });
  if (r.remote) {  // the robots' own processes know their restarts; serve does not
    std::snprintf(buf, sizeof buf, "%-22s %12s %12s\n%-22s %12s %12s\n", "layer restarts", "n/a", "n/a", "stack restarts", "n/a",
                  "n/a");
    out << buf;
  } else {
    row("layer restarts", static_cast<double>(h.restarts), static_cast<double>(a.restarts), "%.0f");
    breakdown("  ", h.restarts_by_layer, a.restarts_by_layer, [](std::size_t i) { return std::string(to_string(static_cast<LayerId>(i))); });
    row("stack restarts", static_cast<double>(h.escalations), static_cast<double>(a.escalations), "%.0f");
  }
  if (h.power_failures + a.power_failures > 0) {
    row("power failures", static_cast<double>(h.power_failures), static_cast<double>(a.power_failures), "%.0f");
    row("checkpoint restores", static_cast<double>(h.checkpoint_restores), static_cast<double>(a.checkpoint_restores), "%.0f");
  }
  if (h.lost_commands + a.lost_commands > 0)  // robots in other processes only (coulomb serve)
    row("commands lost", static_cast<double>(h.lost_commands), static_cast<double>(a.lost_commands), "%.0f");
  if (h.lost_station_cycles + a.lost_station_cycles > 0)  // base stations in other processes only
    row("base-station cycles lost", static_cast<double>(h.lost_station_cycles), static_cast<double>(a.lost_station_cycles), "%.0f");
  std::snprintf(buf, sizeof buf, "dropped balls: %d\n\n", r.dropped_balls);
  out << buf;
  out << format_statistics(r.play, {h.name, a.name});
  return out.str();
}

}  // namespace coulomb
