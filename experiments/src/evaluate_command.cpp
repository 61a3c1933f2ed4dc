#include "evaluate_command.h"

#include "mpi_matches.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/learning/evaluation_stats.h"
#include "coulomb/env/parallel_matches.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

struct Pairing {
  std::size_t a, b;  // indices into the team list
};

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

constexpr std::array<const char*, kOutcomeMeasureCount> kMeasureColumns = {
    "shots", "shots_on_target", "passes_attempted", "passes_completed", "possession_tenths", "fouls"};

// Totals over the paired matches, [0] the candidate's (home in even matches, away in odd ones)
// and [1] the baseline's; goals in the last slot.
using MeasureTotals = std::array<std::array<double, kOutcomeMeasureCount + 1>, 2>;
MeasureTotals measure_totals(const std::vector<MatchOutcome>& outcomes) {
  MeasureTotals t{};
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    for (int side = 0; side < 2; ++side) {
      const int who = (side == 0) == (i % 2 == 0) ? 0 : 1;  // the candidate plays home in even matches
      for (std::size_t k = 0; k < kOutcomeMeasureCount; ++k)
        t[static_cast<std::size_t>(who)][k] += outcomes[i].measures[static_cast<std::size_t>(side)][k];
      t[static_cast<std::size_t>(who)][kOutcomeMeasureCount] += side == 0 ? outcomes[i].home_goals : outcomes[i].away_goals;
    }
  return t;
}

// The measures of `coulomb stats` for both teams, per match: a gain seen as a skill.
std::string soccer_measures(const MeasureTotals& t, std::size_t matches) {
  const double n = static_cast<double>(matches);
  auto per_match = [&](int who, OutcomeMeasure m) { return t[static_cast<std::size_t>(who)][static_cast<std::size_t>(m)] / n; };
  auto goals = [&](int who) { return t[static_cast<std::size_t>(who)][kOutcomeMeasureCount] / n; };
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-36s %10s %10s\n", "per match (coulomb stats)", "candidate", "baseline");
  out << line;
  auto row = [&](const char* name, double a, double b, const char* format) {
    char cells[2][32];
    std::snprintf(cells[0], sizeof cells[0], format, a);
    std::snprintf(cells[1], sizeof cells[1], format, b);
    std::snprintf(line, sizeof line, "%-36s %10s %10s\n", name, cells[0], cells[1]);
    out << line;
  };
  auto share = [](double part, double whole) { return whole > 0.0 ? 100.0 * part / whole : std::nan(""); };
  row("goals", goals(0), goals(1), "%.3f");
  row("shots", per_match(0, OutcomeMeasure::Shots), per_match(1, OutcomeMeasure::Shots), "%.2f");
  row("shots on target", per_match(0, OutcomeMeasure::ShotsOnTarget), per_match(1, OutcomeMeasure::ShotsOnTarget), "%.2f");
  row("conversion (goals per shot) %", share(goals(0), per_match(0, OutcomeMeasure::Shots)),
      share(goals(1), per_match(1, OutcomeMeasure::Shots)), "%.1f");
  row("passes completed", per_match(0, OutcomeMeasure::PassesCompleted), per_match(1, OutcomeMeasure::PassesCompleted), "%.2f");
  row("passes completed of attempted %",
      share(per_match(0, OutcomeMeasure::PassesCompleted), per_match(0, OutcomeMeasure::PassesAttempted)),
      share(per_match(1, OutcomeMeasure::PassesCompleted), per_match(1, OutcomeMeasure::PassesAttempted)), "%.1f");
  const double held = per_match(0, OutcomeMeasure::PossessionTenths) + per_match(1, OutcomeMeasure::PossessionTenths);
  row("possession % (of the time it was held)", share(per_match(0, OutcomeMeasure::PossessionTenths), held),
      share(per_match(1, OutcomeMeasure::PossessionTenths), held), "%.1f");
  row("fouls", per_match(0, OutcomeMeasure::Fouls), per_match(1, OutcomeMeasure::Fouls), "%.2f");
  return out.str();
}

// What the two teams' supervisors saw, per match: faults by kind, exceptions and restarts by
// layer (rows that are 0 for both are left out), as `coulomb match` prints for one match.
std::string fault_breakdown(const std::vector<MatchOutcome>& outcomes) {
  struct Sums {  // wide: many long matches add up
    std::array<long long, kFaultKindCount> by_kind{};
    std::array<long long, kLayerCount> exceptions{}, restarts{};
    long long stack_restarts{0};
  };
  std::array<Sums, 2> sum{};  // candidate, baseline
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    for (int side = 0; side < 2; ++side) {
      Sums& to = sum[(side == 0) == (i % 2 == 0) ? 0 : 1];
      const TeamFaultCounts& f = outcomes[i].faults[static_cast<std::size_t>(side)];
      for (std::size_t k = 0; k < f.by_kind.size(); ++k) to.by_kind[k] += f.by_kind[k];
      for (std::size_t k = 0; k < f.exceptions.size(); ++k) to.exceptions[k] += f.exceptions[k];
      for (std::size_t k = 0; k < f.restarts.size(); ++k) to.restarts[k] += f.restarts[k];
      to.stack_restarts += f.stack_restarts;
    }
  const double n = static_cast<double>(outcomes.size());
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-36s %10s %10s\n", "faults per match (supervisors)", "candidate", "baseline");
  out << line;
  auto row = [&](const std::string& name, long long a, long long b) {
    if (a + b == 0) return;
    std::snprintf(line, sizeof line, "%-36s %10.2f %10.2f\n", name.c_str(), static_cast<double>(a) / n, static_cast<double>(b) / n);
    out << line;
  };
  for (std::size_t k = 0; k < sum[0].by_kind.size(); ++k)
    row(std::string("  ") + to_string(static_cast<FaultKind>(k)), sum[0].by_kind[k], sum[1].by_kind[k]);
  for (std::size_t k = 0; k < sum[0].exceptions.size(); ++k)
    row(std::string("exceptions in ") + to_string(static_cast<LayerId>(k)), sum[0].exceptions[k], sum[1].exceptions[k]);
  for (std::size_t k = 0; k < sum[0].restarts.size(); ++k)
    row(std::string("restarts of ") + to_string(static_cast<LayerId>(k)), sum[0].restarts[k], sum[1].restarts[k]);
  row("stack restarts", sum[0].stack_restarts, sum[1].stack_restarts);
  return out.str();
}

nlohmann::json measures_json(const MeasureTotals& t, std::size_t matches) {
  nlohmann::json j;
  for (int who = 0; who < 2; ++who) {
    nlohmann::json m;
    for (std::size_t k = 0; k < kOutcomeMeasureCount; ++k) m[kMeasureColumns[k]] = t[static_cast<std::size_t>(who)][k] / static_cast<double>(matches);
    m["goals"] = t[static_cast<std::size_t>(who)][kOutcomeMeasureCount] / static_cast<double>(matches);
    j[who == 0 ? "candidate" : "baseline"] = m;
  }
  return j;
}

}  // namespace

void check_evaluation_inputs(const EvaluateOptions& o) {
  std::vector<std::string> teams = o.league;
  if (!teams.empty() && (!o.candidate.empty() || !o.baseline.empty()))
    throw std::invalid_argument("give either --candidate and --baseline or --league");
  if (teams.empty()) {
    if (o.candidate.empty() || o.baseline.empty()) throw std::invalid_argument("evaluate needs --candidate and --baseline");
    teams = {o.candidate, o.baseline};
  }
  if (teams.size() < 2) throw std::invalid_argument("a league needs at least two teams");
  if (o.matches < 2 || o.matches % 2 != 0) throw std::invalid_argument("--matches must be even: each seed is played with sides swapped");
  for (const auto& t : teams) (void)load_team_file(t);
  (void)load_scene_config(o.scene);
}

std::string evaluate(const EvaluateOptions& o, nlohmann::json* headline) {
  check_evaluation_inputs(o);
  std::vector<std::string> teams = o.league;
  const bool league = !teams.empty();
  if (league && (!o.candidate.empty() || !o.baseline.empty()))
    throw std::invalid_argument("give either --candidate and --baseline or --league");
  if (!league) {
    if (o.candidate.empty() || o.baseline.empty()) throw std::invalid_argument("evaluate needs --candidate and --baseline");
    teams = {o.candidate, o.baseline};
  }
  if (teams.size() < 2) throw std::invalid_argument("a league needs at least two teams");
  if (o.matches < 2 || o.matches % 2 != 0) throw std::invalid_argument("--matches must be even: each seed is played with sides swapped");
  std::vector<std::string> names;
  for (const auto& t : teams) names.push_back(load_team_file(t).name);  // every file must load before any match
  const SceneConfig scene = load_scene_config(o.scene);

  std::vector<Pairing> pairings;
  for (std::size_t a = 0; a < teams.size(); ++a)
    for (std::size_t b = a + 1; b < teams.size(); ++b) pairings.push_back({a, b});
  std::vector<MatchSpec> specs;
  for (const Pairing& p : pairings)
    for (int k = 0; k < o.matches / 2; ++k) {
      const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(k);
      specs.push_back({teams[p.a], teams[p.b], seed});
      specs.push_back({teams[p.b], teams[p.a], seed});
    }
  const std::vector<MatchOutcome> outcomes = play_matches_anywhere(specs, scene, o.minutes, o.jobs);

  std::ostringstream csv;
  csv << "match,seed,home,away,home_goals,away_goals";
  for (const char* side : {"home", "away"})
    for (std::size_t k = 0; k < kOutcomeMeasureCount; ++k) csv << "," << side << "_" << kMeasureColumns[k];
  csv << "\n";
  for (std::size_t i = 0; i < specs.size(); ++i) {
    csv << i << "," << specs[i].seed << "," << specs[i].home << "," << specs[i].away << "," << outcomes[i].home_goals << ","
        << outcomes[i].away_goals;
    for (const TeamMeasures& m : outcomes[i].measures)
      for (const int v : m) csv << "," << v;
    csv << "\n";
  }
  if (!o.csv.empty()) write_file_atomically(o.csv, csv.str());

  std::ostringstream out;
  if (!league) {
    // Candidate's view; the unit of resampling is a seed: both side-swapped matches together.
    int wins = 0, draws = 0, losses = 0, seed_wins = 0, seed_losses = 0;
    std::vector<double> pair_gd;
    double total = 0.0;
    for (std::size_t i = 0; i < specs.size(); i += 2) {
      const int gd1 = outcomes[i].home_goals - outcomes[i].away_goals;        // candidate at home
      const int gd2 = outcomes[i + 1].away_goals - outcomes[i + 1].home_goals;  // candidate away
      for (int gd : {gd1, gd2}) {
        wins += gd > 0;
        draws += gd == 0;
        losses += gd < 0;
        total += gd;
      }
      pair_gd.push_back(0.5 * (gd1 + gd2));
      seed_wins += gd1 + gd2 > 0;
      seed_losses += gd1 + gd2 < 0;
    }
    const double mean = total / static_cast<double>(specs.size());
    const Interval ci = bootstrap_mean_interval(pair_gd, 0.95, 10000, o.seed);
    out << names[0] << " (candidate) vs " << names[1] << " (baseline): " << specs.size() << " matches of " << o.minutes
        << " min, seeds " << o.seed << ".." << o.seed + static_cast<std::uint64_t>(o.matches / 2) - 1 << ", sides swapped\n";
    out << "wins " << wins << "  draws " << draws << "  losses " << losses << "\n";
    out << "mean goal difference " << fmt("%+.3f", mean) << "  95% bootstrap interval [" << fmt("%+.3f", ci.low) << ", "
        << fmt("%+.3f", ci.high) << "] (over seeds, 10000 resamples)\n";
    // The two side-swapped matches of a seed are not independent: the sign test counts seeds.
    out << "sign test over seeds: " << seed_wins << " won, " << seed_losses << " lost, p = "
        << fmt("%.4g", sign_test_p_value(seed_wins, seed_losses)) << " (two-sided, tied seeds dropped)\n";
    const MeasureTotals totals = measure_totals(outcomes);
    out << soccer_measures(totals, outcomes.size()) << fault_breakdown(outcomes);
    if (headline != nullptr)
      *headline = {{"summary", std::to_string(wins) + "-" + std::to_string(draws) + "-" + std::to_string(losses) + ", mean " +
                                   fmt("%+.3f", mean) + " [" + fmt("%+.3f", ci.low) + ", " + fmt("%+.3f", ci.high) + "]"},
                   {"wins", wins}, {"draws", draws}, {"losses", losses}, {"mean_goal_difference", mean},
                   {"interval", {ci.low, ci.high}}, {"matches", specs.size()}, {"minutes", o.minutes},
                   {"per_match", measures_json(totals, outcomes.size())}};
  } else {
    const std::size_t n = teams.size();
    std::vector<std::vector<double>> win(n, std::vector<double>(n, 0.0));
    std::vector<int> w(n), d(n), l(n), gf(n), ga(n);
    std::size_t s = 0;
    for (const Pairing& p : pairings)
      for (int k = 0; k < o.matches; ++k, ++s) {
        const bool a_home = k % 2 == 0;
        const int ga_ = a_home ? outcomes[s].home_goals : outcomes[s].away_goals;
        const int gb = a_home ? outcomes[s].away_goals : outcomes[s].home_goals;
        gf[p.a] += ga_;
        ga[p.a] += gb;
        gf[p.b] += gb;
        ga[p.b] += ga_;
        if (ga_ > gb) {
          ++w[p.a], ++l[p.b], win[p.a][p.b] += 1.0;
        } else if (ga_ < gb) {
          ++w[p.b], ++l[p.a], win[p.b][p.a] += 1.0;
        } else {
          ++d[p.a], ++d[p.b], win[p.a][p.b] += 0.5, win[p.b][p.a] += 0.5;
        }
      }
    const std::vector<double> rating = bradley_terry_ratings(win);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return rating[x] > rating[y]; });
    char line[256];
    std::snprintf(line, sizeof line, "%-20s %4s %4s %4s %4s %5s %5s %5s %7s %9s\n", "team", "P", "W", "D", "L", "GF", "GA", "GD",
                  "points", "BT (Elo)");
    out << "league: " << n << " teams, " << o.matches << " matches per pairing (" << o.minutes << " min, sides swapped)\n" << line;
    for (std::size_t i : order) {
      std::snprintf(line, sizeof line, "%-20s %4d %4d %4d %4d %5d %5d %+5d %7d %9.0f\n", names[i].c_str(), w[i] + d[i] + l[i],
                    w[i], d[i], l[i], gf[i], ga[i], gf[i] - ga[i], 3 * w[i] + d[i], rating[i]);
      out << line;
    }
    if (headline != nullptr) {
      nlohmann::json table = nlohmann::json::array();
      for (std::size_t i : order)
        table.push_back({{"team", names[i]}, {"wins", w[i]}, {"draws", d[i]}, {"losses", l[i]}, {"rating", rating[i]}});
      *headline = {{"summary", "league of " + std::to_string(n) + ", top " + names[order[0]]}, {"league", table},
                   {"minutes", o.minutes}};
    }
  }
  if (!o.csv.empty()) out << "per-match results: " << o.csv << "\n";
  return out.str();
}

}  // namespace coulomb
