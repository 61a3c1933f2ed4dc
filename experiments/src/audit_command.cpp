#include "audit_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/number_text.h"
#include "coulomb/core/xml_file.h"
#include "coulomb/env/mjcf.h"
#include "coulomb/decision/tree.h"
#include "coulomb/env/scene_config.h"
#include "decision_audit.h"
#include "replay_html.h"
#include "run_program.h"
#include "worker_processes.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string robot_text(int robot) { return robot_name(team_of(robot), robot % kPlayersPerTeam); }

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string mean_text(const std::vector<double>& values) {
  if (values.empty()) return "";
  double sum = 0.0;
  for (const double v : values) sum += v;
  return exact_number_text(sum / static_cast<double>(values.size()));
}

MatchConfig match_config(const AuditOptions& o, const SceneConfig& scene, const TeamFile& team, const TeamFile& opponent, int i) {
  MatchConfig c;
  c.scene = scene;
  c.home = team;
  c.away = opponent;
  c.seed = o.seed + static_cast<std::uint64_t>(i);
  c.minutes = o.minutes;
  return c;
}

json to_json(const JudgedDecision& d) {
  json alternatives = json::array();
  for (const AlternativeValue& a : d.alternatives) alternatives.push_back({{"local", a.local}, {"values", a.values}, {"mean", a.mean}});
  return {{"match", d.at.match}, {"cycle", d.at.cycle}, {"robot", d.at.robot}, {"t", d.t}, {"strategy", d.strategy},
          {"taken", d.taken}, {"best", d.best}, {"regret", d.regret}, {"regret_error", std::isfinite(d.regret_error) ? json(d.regret_error) : json(nullptr)},
          {"confirm_best", d.confirm_best}, {"confirm_taken", d.confirm_taken}, {"verdict", static_cast<int>(d.verdict)},
          {"alternatives", alternatives}};
}

JudgedDecision from_json(const json& j) {
  JudgedDecision d;
  d.at = {j.at("match").get<int>(), j.at("cycle").get<std::int64_t>(), j.at("robot").get<int>()};
  d.t = j.at("t").get<double>();
  d.strategy = j.at("strategy").get<int>();
  d.taken = j.at("taken").get<int>();
  d.best = j.at("best").get<int>();
  d.regret = j.at("regret").get<double>();
  d.regret_error = j.at("regret_error").is_null() ? std::numeric_limits<double>::quiet_NaN() : j.at("regret_error").get<double>();
  d.confirm_best = j.at("confirm_best").get<std::vector<double>>();
  d.confirm_taken = j.at("confirm_taken").get<std::vector<double>>();
  d.verdict = static_cast<Verdict>(j.at("verdict").get<int>());
  for (const json& a : j.at("alternatives"))
    d.alternatives.push_back({a.at("local").get<int>(), a.at("values").get<std::vector<double>>(), a.at("mean").get<double>()});
  return d;
}

struct Tally {
  int best{0}, acceptable{0}, poor{0};
  void add(Verdict v) { (v == Verdict::Best ? best : v == Verdict::Acceptable ? acceptable : poor) += 1; }
  int total() const { return best + acceptable + poor; }
  json to_json() const { return {{"best", best}, {"acceptable", acceptable}, {"poor", poor}}; }
};

// Gnuplot: two panels of stacked bars, verdicts by strategy and by the local decision taken.
std::string figure_script(const std::string& terminal, const std::string& output) {
  return "set terminal " + terminal + " size 1000,420\nset output '" + output +
         "'\nset multiplot layout 1,2\nset style data histograms\nset style histogram rowstacked\n"
         "set style fill solid 0.85 border -1\nset boxwidth 0.7\nset key above\nset ylabel 'decisions'\n"
         "set xtics rotate by -35\nset yrange [0:*]\n"
         "set title 'by strategy'\nplot 'audit-by-strategy.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title "
         "'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'\n"
         "set title 'by local decision taken'\nplot 'audit-by-local.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 "
         "title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'\nunset multiplot\n";
}

std::string tally_table(const std::string& heading, const std::map<std::string, Tally>& rows) {
  std::string h = "<h2>" + xml_escape(heading) + "</h2>\n<table><tr><th></th><th>best</th><th>acceptable</th><th>poor</th><th>decisions</th></tr>\n";
  for (const auto& [name, t] : rows)
    h += "<tr><td>" + xml_escape(name) + "</td><td>" + std::to_string(t.best) + "</td><td>" + std::to_string(t.acceptable) + "</td><td>" +
         std::to_string(t.poor) + "</td><td>" + std::to_string(t.total()) + "</td></tr>\n";
  return h + "</table>\n";
}

}  // namespace

void check_audit_inputs(const AuditOptions& o) {
  if (o.team.empty() || o.opponent.empty()) throw std::invalid_argument("audit needs --team and --opponent");
  if (o.out.empty()) throw std::invalid_argument("audit needs --out DIR");
  if (o.matches < 1 || o.matches > 1000) throw std::invalid_argument("--matches must be 1 to 1000");
  if (o.decisions < 1 || o.decisions > 100000) throw std::invalid_argument("--decisions must be 1 to 100000");
  if (o.noise_seeds < 1 || o.noise_seeds > 20) throw std::invalid_argument("--noise-seeds must be 1 to 20");
  if (!std::isfinite(o.margin) || o.margin < 0) throw std::invalid_argument("--margin must be a finite number of at least 0");
  if (!std::isfinite(o.horizon) || o.horizon <= 0 || o.horizon > 60) throw std::invalid_argument("--horizon must be above 0 and at most 60 s");
  if (!std::isfinite(o.minutes) || o.minutes <= 0 || o.horizon >= o.minutes * 60)
    throw std::invalid_argument("--minutes must be positive and longer than the horizon");
  if (fs::exists(o.out) && !fs::is_directory(o.out)) throw std::invalid_argument(o.out + ": not a directory");
  load_scene_config(o.scene);
  for (const std::string& path : {o.team, o.opponent}) {
    const TeamFile t = load_team_file(path);
    load_tree(t.tree_path, t.theta);
  }
}

std::string audit_command(const AuditOptions& o, json* headline) {
  check_audit_inputs(o);
  const SceneConfig scene = load_scene_config(o.scene);
  const TeamFile team = load_team_file(o.team), opponent = load_team_file(o.opponent);
  fs::create_directories(o.out);
  if (fs::is_directory(o.out + "/replays"))  // an earlier audit's replays would pass for this one's
    for (const fs::directory_entry& e : fs::directory_iterator(o.out + "/replays")) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.size() > 1 && name[0] == 'd' &&
          (ends_with(name, "-taken.html") || ends_with(name, "-best.html") || ends_with(name, ".jsonl")))
        fs::remove(e.path());
    }
  if (o.replays) fs::create_directories(o.out + "/replays");
  const std::string work = o.out + "/.work";

  // Pass 1: where each match's field players decide in play.
  const std::vector<std::string> found = run_in_worker_processes(o.matches, o.jobs, work, [&](int i) {
    std::string text;
    for (const std::int64_t c : decision_cycles(match_config(o, scene, team, opponent, i), o.horizon)) text += std::to_string(c) + "\n";
    return text;
  });
  std::vector<std::vector<std::int64_t>> cycles(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    std::istringstream in(found[i]);
    for (std::int64_t c; in >> c;) cycles[i].push_back(c);
  }
  const std::vector<DecisionSample> samples = sample_decisions(cycles, o.decisions, o.seed);
  std::map<std::tuple<int, std::int64_t, int>, int> id_of;
  std::vector<std::vector<DecisionSample>> by_match(static_cast<std::size_t>(o.matches));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    id_of[{samples[i].match, samples[i].cycle, samples[i].robot}] = static_cast<int>(i);
    by_match[static_cast<std::size_t>(samples[i].match)].push_back(samples[i]);
  }

  // Pass 2: each match played again, branched at its decisions.
  AuditSettings settings;
  settings.horizon = o.horizon;
  settings.noise_seeds = o.noise_seeds;
  settings.margin = o.margin;
  settings.seed = o.seed;
  const std::vector<std::string> judged_text = run_in_worker_processes(o.matches, o.jobs, work, [&](int i) {
    PoorDecisionHook replays = [&](const Match& at, const JudgedDecision& d, int horizon) {
      const std::string stem = o.out + "/replays/d" + std::to_string(id_of.at({d.at.match, d.at.cycle, d.at.robot}));
      for (const auto& [kind, local] : {std::pair<std::string, int>{"taken", d.taken}, {"best", d.best}}) {
        const std::string log = stem + "-" + kind + ".jsonl";
        play_alternative(at, d.at.robot, d.strategy, d.taken, local, std::nullopt, horizon, log);
        write_replay_html(log, stem + "-" + kind + ".html");
        fs::remove(log);
      }
    };
    if (!o.replays) replays = nullptr;
    json list = json::array();
    for (const JudgedDecision& d : judge_match(match_config(o, scene, team, opponent, i), by_match[static_cast<std::size_t>(i)],
                                               settings, replays))
      list.push_back(to_json(d));
    return list.dump();
  });
  std::vector<JudgedDecision> judged;
  for (const std::string& text : judged_text)
    for (const json& j : json::parse(text)) judged.push_back(from_json(j));

  const std::vector<std::string>& strategies = team.theta.strategies();
  const std::vector<std::string>& locals = team.theta.locals();
  auto local_name = [&](int l) { return l >= 0 && static_cast<std::size_t>(l) < locals.size() ? locals[static_cast<std::size_t>(l)] : "?"; };
  auto strategy_name = [&](int s) {
    return s >= 0 && static_cast<std::size_t>(s) < strategies.size() ? strategies[static_cast<std::size_t>(s)] : "?";
  };

  std::ostringstream decisions, alternatives;
  decisions << "id,match,seed,t,cycle,robot,strategy,taken,best,taken_value,best_value,confirm_taken,confirm_best,regret,regret_error,verdict\n";
  alternatives << "id,local,mean";
  for (int k = 0; k < o.noise_seeds; ++k) alternatives << ",value_" << k;
  alternatives << "\n";
  Tally overall;
  int poor_beyond_noise = 0;  // poor, and the regret more than two standard errors
  std::map<std::string, Tally> by_strategy, by_local;
  double regret_sum = 0.0;
  std::string poor_rows;
  auto linked = [&](std::size_t id, const std::string& kind, const std::string& at, const std::string& name) {
    if (!o.replays) return xml_escape(name);
    return "<a href=\"replays/d" + std::to_string(id) + "-" + kind + ".html" + at + "\">" + xml_escape(name) + "</a>";
  };
  for (std::size_t id = 0; id < judged.size(); ++id) {
    const JudgedDecision& d = judged[id];
    double taken_value = 0.0, best_value = 0.0;
    for (const AlternativeValue& a : d.alternatives) {
      if (a.local == d.taken) taken_value = a.mean;
      if (a.local == d.best) best_value = a.mean;
      alternatives << id << "," << local_name(a.local) << "," << exact_number_text(a.mean);
      for (const double v : a.values) alternatives << "," << exact_number_text(v);
      alternatives << "\n";
    }
    decisions << id << "," << d.at.match << "," << o.seed + static_cast<std::uint64_t>(d.at.match) << "," << exact_number_text(d.t) << ","
              << d.at.cycle << "," << robot_text(d.at.robot) << "," << strategy_name(d.strategy) << "," << local_name(d.taken) << ","
              << local_name(d.best) << "," << exact_number_text(taken_value) << "," << exact_number_text(best_value) << ","
              << mean_text(d.confirm_taken) << "," << mean_text(d.confirm_best) << "," << exact_number_text(d.regret) << ","
              << (std::isfinite(d.regret_error) ? exact_number_text(d.regret_error) : std::string()) << "," << verdict_name(d.verdict) << "\n";
    overall.add(d.verdict);
    by_strategy[strategy_name(d.strategy)].add(d.verdict);
    by_local[local_name(d.taken)].add(d.verdict);
    regret_sum += d.regret;
    if (d.verdict == Verdict::Poor && std::isfinite(d.regret_error) && d.regret > 2 * d.regret_error) ++poor_beyond_noise;
    if (d.verdict == Verdict::Poor) {
      const std::string at = "#t=" + fixed_text(d.t, 2) + "&amp;sel=" + robot_text(d.at.robot);
      poor_rows += "<tr><td>" + std::to_string(id) + "</td><td>" + std::to_string(o.seed + static_cast<std::uint64_t>(d.at.match)) +
                   "</td><td>" + fixed_text(d.t, 2) + "</td><td>" + robot_text(d.at.robot) + "</td><td>" + xml_escape(strategy_name(d.strategy)) +
                   "</td><td>" + linked(id, "taken", at, local_name(d.taken)) + " " + fixed_text(taken_value, 3) + "</td><td>" +
                   linked(id, "best", at, local_name(d.best)) + " " + fixed_text(best_value, 3) + "</td><td>" + fixed_text(d.regret, 3) +
                   (std::isfinite(d.regret_error) ? " &plusmn; " + fixed_text(d.regret_error, 3) : std::string()) + "</td></tr>\n";
    }
  }
  write_file_atomically(o.out + "/decisions.csv", decisions.str());
  write_file_atomically(o.out + "/alternatives.csv", alternatives.str());

  auto data = [](const std::map<std::string, Tally>& rows) {
    std::string text = "# name best acceptable poor\n";
    for (const auto& [name, t] : rows)
      text += "\"" + name + "\" " + std::to_string(t.best) + " " + std::to_string(t.acceptable) + " " + std::to_string(t.poor) + "\n";
    return text;
  };
  write_file_atomically(o.out + "/audit-by-strategy.dat", data(by_strategy));
  write_file_atomically(o.out + "/audit-by-local.dat", data(by_local));
  write_file_atomically(o.out + "/audit.gp", figure_script("svg noenhanced", "audit.svg") + figure_script("pngcairo noenhanced", "audit.png"));
  const bool plotted = run_program({"gnuplot", "audit.gp"}, o.out) == 0;

  json strategy_json = json::object(), local_json = json::object();
  for (const auto& [name, t] : by_strategy) strategy_json[name] = t.to_json();
  for (const auto& [name, t] : by_local) local_json[name] = t.to_json();
  const double mean_regret = judged.empty() ? 0.0 : regret_sum / static_cast<double>(judged.size());
  const json summary = {{"team", o.team}, {"opponent", o.opponent}, {"matches", o.matches}, {"seed", o.seed}, {"minutes", o.minutes},
                        {"decisions", judged.size()}, {"horizon", o.horizon}, {"noise_seeds", o.noise_seeds}, {"margin", o.margin},
                        {"verdicts", overall.to_json()}, {"by_strategy", strategy_json}, {"by_local", local_json},
                        {"mean_regret", mean_regret},
                        {"poor_beyond_two_standard_errors", o.noise_seeds >= 2 ? json(poor_beyond_noise) : json(nullptr)}};
  write_file_atomically(o.out + "/summary.json", summary.dump(2) + "\n");

  std::string figure;
  if (plotted) {
    std::ifstream svg(o.out + "/audit.svg", std::ios::binary);
    figure.assign(std::istreambuf_iterator<char>(svg), std::istreambuf_iterator<char>());
    const auto start = figure.find("<svg");
    figure = start == std::string::npos ? std::string() : figure.substr(start);
  }
  std::string page = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>coulomb audit</title>\n"
                     "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse;margin:1em 0}"
                     "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}td:first-child{text-align:left}</style></head><body>\n";
  page += "<h1>Decision audit: " + xml_escape(team.name) + " against " + xml_escape(opponent.name) + "</h1>\n<p>" +
          std::to_string(judged.size()) + " decisions of the field players, drawn uniformly from " + std::to_string(o.matches) + " matches of " +
          fixed_text(o.minutes, 1) + " min (seeds " + std::to_string(o.seed) + " to " + std::to_string(o.seed + static_cast<std::uint64_t>(o.matches) - 1) +
          "). Each alternative Local decision of the robot's strategy replaced the tree's for as long as the tree kept its own, over a horizon of " +
          fixed_text(o.horizon, 1) + " s, on " + std::to_string(o.noise_seeds) +
          " noise seeds (the first the match's own); its value is the team's primary reinforcement over the horizon. When an alternative "
          "beat the tree's decision there, both were played again on as many fresh seeds and the regret is their difference there. "
          "Best: no alternative beat the tree's decision (or not on the fresh seeds); acceptable: a regret within " +
          exact_number_text(o.margin) + "; poor: more.</p>\n";
  page += "<p><b>" + std::to_string(overall.best) + " best, " + std::to_string(overall.acceptable) + " acceptable, " +
          std::to_string(overall.poor) + " poor</b>" +
          (o.noise_seeds >= 2 ? " (" + std::to_string(poor_beyond_noise) + " of them with a regret above two standard errors)" : std::string()) +
          "; mean regret " + fixed_text(mean_regret, 4) + ".</p>\n";
  page += figure.empty() ? "<p>(gnuplot did not run: no figure)</p>\n" : figure + "\n";
  page += tally_table("By strategy", by_strategy) + tally_table("By local decision taken", by_local);
  page += std::string("<h2>Poor decisions</h2>\n") +
          (o.replays ? "<p>Each replay starts at the decision; the first is what the robot did, the second the best alternative.</p>\n"
                     : "<p>(written without replays)</p>\n") +
          "<table><tr><th>id</th><th>seed</th><th>t (s)</th><th>robot</th><th>strategy</th><th>taken, value</th>"
          "<th>best, value</th><th>regret &plusmn; s.e.</th></tr>\n" +
          poor_rows + "</table>\n</body></html>\n";
  write_file_atomically(o.out + "/index.html", page);

  if (headline != nullptr)
    *headline = {{"summary", std::to_string(overall.best) + " best, " + std::to_string(overall.acceptable) + " acceptable, " +
                                 std::to_string(overall.poor) + " poor"},
                 {"folder", o.out}};
  std::ostringstream out;
  out << "audited " << judged.size() << " decisions of " << team.name << " against " << opponent.name << " in " << o.matches
      << " matches: " << overall.best << " best, " << overall.acceptable << " acceptable, " << overall.poor << " poor (mean regret "
      << fixed_text(mean_regret, 4);
  if (o.noise_seeds >= 2) out << "; " << poor_beyond_noise << " poor by more than two standard errors";
  out << ")\n";
  for (const auto& [name, t] : by_strategy)
    out << "  " << name << ": " << t.best << " best, " << t.acceptable << " acceptable, " << t.poor << " poor\n";
  out << "results: " << o.out << "/ (decisions.csv, alternatives.csv, summary.json, index.html" << (plotted ? ", audit.svg, audit.png" : "; gnuplot missing: no figure")
      << ")\n";
  return out.str();
}

}  // namespace coulomb
