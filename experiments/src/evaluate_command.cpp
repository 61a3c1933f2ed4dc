#include "evaluate_command.h"

#include "mpi_matches.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/learning/evaluation_stats.h"
#include "coulomb/env/parallel_matches.h"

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
  csv << "match,seed,home,away,home_goals,away_goals\n";
  for (std::size_t i = 0; i < specs.size(); ++i)
    csv << i << "," << specs[i].seed << "," << specs[i].home << "," << specs[i].away << "," << outcomes[i].home_goals << ","
        << outcomes[i].away_goals << "\n";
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
    if (headline != nullptr)
      *headline = {{"summary", std::to_string(wins) + "-" + std::to_string(draws) + "-" + std::to_string(losses) + ", mean " +
                                   fmt("%+.3f", mean) + " [" + fmt("%+.3f", ci.low) + ", " + fmt("%+.3f", ci.high) + "]"},
                   {"wins", wins}, {"draws", draws}, {"losses", losses}, {"mean_goal_difference", mean},
                   {"interval", {ci.low, ci.high}}, {"matches", specs.size()}, {"minutes", o.minutes}};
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
