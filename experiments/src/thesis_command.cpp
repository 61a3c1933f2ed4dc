#include "thesis_command.h"
#include "thesis_localization.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "audit_command.h"
#include "coulomb/env/fault_ledger.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/protocol/names.h"
#include "fault_schedule.h"
#include "worker_processes.h"
#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/decision/tree.h"
#include "coulomb/params/team_file.h"
#include "coulomb/core/number_text.h"
#include "run_program.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Budget {
  int matches, decisions, noise_seeds;
  double minutes, horizon;
};

Budget budget_of(const std::string& name) {
  if (name == "short") return {2, 4, 2, 0.5, 1.0};
  if (name == "full") return {11, 55, 3, 10.0, 3.0};
  throw std::invalid_argument("--budget is short or full, not '" + name + "'");
}

json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return json::parse(in);
}

// A reference learner's team: the sweep folder's params.xml (training seed 0's), else training
// seed 0's own run folder (a learner whose team names a tree of its own there: the MDPs).
std::string reference_team(const std::string& sweep) {
  const std::string top = sweep + "/params.xml";
  if (fs::exists(top)) return top;
  const fs::path runs = fs::path(sweep) / "setting-0" / "seed-0" / "runs";
  std::vector<std::string> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(runs, ec))
    if (fs::is_regular_file(e.path() / "params.xml")) found.push_back((e.path() / "params.xml").string());
  std::sort(found.begin(), found.end());
  return found.empty() ? top : found.front();
}

struct AuditedTeam {
  std::string label, file;
};

std::string fig6_2(const ThesisOptions& o) {
  const Budget b = budget_of(o.budget);
  const std::string dir = o.out + "/fig6.2";
  std::vector<AuditedTeam> teams = {{"baseline", o.baseline}};
  // The reference learners, where they exist; the short budget audits the baseline alone.
  std::string skipped;  // reference teams that do not play today's game, and why
  if (o.budget == "full")
    for (const char* learner : {"cmaes", "soccer-mdp", "psi-mdp", "error-correction", "actor-critic"}) {
      const std::string file = reference_team(o.reference + "/" + learner + "-vs-baseline");
      if (!fs::exists(file)) {
        skipped += "- " + std::string(learner) + ": no `" + file + "`\n";
        continue;
      }
      try {
        const TeamFile t = load_team_file(file);
        load_tree(t.tree_path, t.theta);
        teams.push_back({learner, file});
      } catch (const ConfigError& e) {
        skipped += "- " + std::string(learner) + " (`" + file + "`): " + e.what() + "\n";
      }
    }
  std::ostringstream csv, commands, table, out;
  csv << "team,file,decisions,best,acceptable,poor,poor_beyond_two_standard_errors,mean_regret\n";
  std::string data = "# team best acceptable poor\n";
  for (const AuditedTeam& t : teams) {
    AuditOptions a;
    a.team = t.file;
    a.opponent = o.baseline;
    a.scene = o.scene;
    a.matches = b.matches;
    a.decisions = b.decisions;
    a.minutes = b.minutes;
    a.horizon = b.horizon;
    a.noise_seeds = b.noise_seeds;
    a.seed = 1;
    a.jobs = o.jobs;
    a.replays = t.label == "baseline";  // the learners' pages list their poor decisions without replays: the folder stays small
    a.out = dir + "/" + t.label;
    out << audit_command(a);
    const json s = read_json(a.out + "/summary.json");
    const json& v = s.at("verdicts");
    const int best = v.at("best").get<int>(), acceptable = v.at("acceptable").get<int>(), poor = v.at("poor").get<int>();
    const json& beyond_json = s.at("poor_beyond_two_standard_errors");
    const std::string beyond = beyond_json.is_null() ? "n/a" : std::to_string(beyond_json.get<int>());
    const int n = s.at("decisions").get<int>();
    csv << t.label << "," << t.file << "," << n << "," << best << "," << acceptable << "," << poor << "," << beyond << ","
        << exact_number_text(s.at("mean_regret").get<double>()) << "\n";
    data += "\"" + t.label + "\" " + std::to_string(best) + " " + std::to_string(acceptable) + " " + std::to_string(poor) + "\n";
    table << "| " << t.label << " (`" << t.label << "/`) | " << n << " | " << best << " | " << acceptable << " | " << poor << " | " << beyond
          << " | " << fixed_text(s.at("mean_regret").get<double>(), 4) << " |\n";
    commands << "build/experiments/coulomb audit --team " << t.file << " --opponent " << o.baseline << " --matches " << b.matches
             << " --decisions " << b.decisions << " --minutes " << exact_number_text(b.minutes) << " --horizon "
             << exact_number_text(b.horizon) << " --noise-seeds " << b.noise_seeds << " --seed 1 --jobs " << o.jobs
             << (a.replays ? "" : " --no-replays") << " --out " << a.out << "\n";
  }
  write_file_atomically(dir + "/fig6.2.csv", csv.str());
  write_file_atomically(dir + "/fig6.2.dat", data);
  std::string plot;
  for (const char* terminal : {"svg noenhanced size 800,420\nset output 'fig6.2.svg'", "pngcairo noenhanced size 800,420\nset output 'fig6.2.png'"})
    plot += std::string("set terminal ") + terminal +
            "\nset style data histograms\nset style histogram rowstacked\nset style fill solid 0.85 border -1\nset boxwidth 0.6\n"
            "set key above\nset ylabel 'decisions'\nset yrange [0:*]\nset title 'Decisions judged against every alternative (coulomb audit)'\n"
            "plot 'fig6.2.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', "
            "'' using 4 title 'poor' lc rgb '#c62828'\n";
  write_file_atomically(dir + "/fig6.2.gp", plot);
  const bool plotted = run_program({"gnuplot", "fig6.2.gp"}, dir) == 0;

  std::string readme =
      "# Fig. 6.2: decisions judged\n\n"
      "Generated by `build/experiments/coulomb thesis fig6.2 --budget " + o.budget + " --jobs " + std::to_string(o.jobs) +
      "`; do not edit by hand.\n\n"
      "## The thesis\n\n"
      "> Furthermore, it cannot be claimed the intelligence algorithms were 100% successful because there were some cases "
      "where better decisions could have been made. [...] Figure 6.2 shows the system performance in terms of decisions made "
      "in the 11 matches during the competitions. Totally 55 random decisions were selected for this evaluation.\n\n"
      "The figure itself (an image) is not in our copy of the text, so its proportions cannot be compared; the text says the "
      "decisions were judged, not how.\n\n"
      "## Ours\n\n"
      "`coulomb audit` draws " + std::to_string(b.decisions) + " decisions of the home team's field players uniformly from " +
      std::to_string(b.matches) + " seeded matches of " + fixed_text(b.minutes, 1) +
      " min against the baseline (seeds 1 to " + std::to_string(b.matches) +
      ", the audited team at home). At each, the whole match state is branched (MuJoCo's data, every agent stack, both base "
      "stations, the referee, every generator) and every Local decision of the robot's strategy block is forced in place of "
      "the tree's for as long as the tree keeps its own decision, at most " + fixed_text(b.horizon, 1) + " s; the value is the "
      "team's primary reinforcement over that horizon (goals ±1, possession changes ±0.1, ball progress), the mean over " +
      std::to_string(b.noise_seeds) + " noise seeds shared by all alternatives (the first the match's own). "
      "When an alternative beat the tree's decision on those seeds, both are played again on as many fresh seeds (the best "
      "of about ten noisy means is lucky on the seeds that picked it) and the regret is their mean difference there. "
      "**best**: no alternative beat the tree's decision, or not on the fresh seeds; **acceptable**: a regret within 0.01 "
      "(about a metre of ball progress); **poor**: more. A regret within two standard errors of the fresh differences may "
      "be the noise's.\n\n"
      "| team (folder) | decisions | best | acceptable | poor | poor beyond 2 s.e. | mean regret |\n|---|---|---|---|---|---|---|\n" +
      table.str() + "\n" + (plotted ? "![fig. 6.2](fig6.2.svg)\n\n" : "(gnuplot was missing: no figure)\n\n") +
      (skipped.empty() ? std::string()
                       : "Not audited: these reference teams do not load with today's game (they were trained on the earlier "
                         "one; the learning work regenerates them):\n\n" + skipped + "\n") +
      "Each team's folder has `index.html` (its figure by strategy and by local decision, and its poor decisions; the "
      "baseline's with replays of what the robot did and of the best alternative), `decisions.csv`, `alternatives.csv` and "
      "`summary.json`.\n\n"
      "## What differs from the thesis\n\n"
      "- Judged by the simulation's counterfactuals, not by eye, and in simulated matches, not at RoboCup 2010.\n"
      "- A decision here is one robot's Local decision in one 30 Hz cycle; the alternatives are the Local decisions its "
      "strategy block holds (about ten), which includes ones a coach would never consider in that state (e.g. Clear without "
      "the ball): a poor verdict says an alternative did better over the horizon, not that a sensible one did.\n"
      "- The short horizon values what follows quickly (possession, ball progress); a decision that pays off later is not seen.\n"
      "- Each reference learner is represented by one team, its training seed 0's (results/reference/README.md), not by "
      "all 8 of its seeds: a learner whose seed 0 kept the starting θ (the baseline's) audits exactly as the baseline "
      "does. The audit shows where a learned θ changes the values of the decisions, not whether the learner wins more.\n\n"
      "## Commands\n\n```sh\n" + commands.str() + "```\n";
  write_file_atomically(dir + "/README.md", readme);
  if (!skipped.empty()) out << "not audited (see README.md):\n" << skipped;
  out << "fig6.2: " << dir << "/ (fig6.2.csv, README.md" << (plotted ? ", fig6.2.svg, fig6.2.png" : "; gnuplot missing: no figure") << ")\n";
  return out.str();
}

// The rows of fig. 6.1's table: the kind of an injected fault, exceptions by their layer.
std::string fault_label(const FaultWindow& w) {
  if (w.type == FaultType::LayerException) return std::string("exception in ") + to_string(w.layer);
  const std::string text = fault_text(w);
  return text.substr(0, text.find(':'));
}

double percentile(std::vector<std::int64_t> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return static_cast<double>(v[std::min(i, v.size() - 1)]);
}

std::string background_text(const std::array<std::size_t, kFaultKindCount>& faults) {
  std::string text;
  for (int k = 0; k < kFaultKindCount; ++k)
    if (faults[static_cast<std::size_t>(k)] > 0)
      text += std::string(text.empty() ? " " : ", ") + to_string(static_cast<FaultKind>(k)) + " " + std::to_string(faults[static_cast<std::size_t>(k)]);
  return text.empty() ? " none" : text;
}

std::string cycles_text(double v) { return std::isfinite(v) ? fixed_text(v, 0) : "—"; }

std::string fig6_1(const ThesisOptions& o) {
  const bool full = o.budget == "full";
  const int matches = full ? 33 : 2;
  const double minutes = full ? 10.0 : 1.0;
  const int power_match = full ? 16 : 1;  // one power failure, as the thesis's battery
  const FaultWindow power{FaultType::PowerFailure, 2, full ? 300.0 : 25.0, full ? 320.0 : 33.0, LayerId::Gate};
  const std::string dir = o.out + "/fig6.1";
  fs::create_directories(dir);
  const SceneConfig scene = load_scene_config(o.scene);
  const TeamFile team = load_team_file(o.baseline);
  load_tree(team.tree_path, team.theta);
  auto config_of = [&](int i) {
    MatchConfig c;
    c.scene = scene;
    c.home = team;
    c.away = team;
    c.seed = static_cast<std::uint64_t>(i + 1);
    c.minutes = minutes;
    c.faults = competition_faults(c.seed, minutes * 60.0);
    if (i == power_match) {  // the cut robot's own windows inside the cut could not happen
      c.faults.erase(std::remove_if(c.faults.begin(), c.faults.end(),
                                    [&](const FaultWindow& w) {
                                      return w.robot == power.robot && w.from < power.to + 1.0 && power.from < w.to + 1.0;
                                    }),
                     c.faults.end());
      c.faults.push_back(power);
    }
    return c;
  };
  const std::vector<std::string> results = run_in_worker_processes(matches, o.jobs, dir + "/.work", [&](int i) {
    const MatchConfig c = config_of(i);
    json j;
    try {
      Match m(c);
      FaultLedger ledger(c);
      while (m.step()) ledger.observe(m);
      const MatchResult r = m.result();
      json outcomes = json::array();
      for (const FaultOutcome& f : ledger.outcomes())
        outcomes.push_back({{"fault", fault_text(f.window)}, {"label", fault_label(f.window)}, {"robot", f.window.robot},
                            {"detected", f.detected}, {"recovered", f.recovered}, {"recovery_cycles", f.recovery_cycles},
                            {"events", f.events}, {"layer_restarts", f.layer_restarts}, {"stack_restarts", f.stack_restarts}});
      j = {{"outcomes", outcomes}, {"background", ledger.background()}, {"background_faults", ledger.background_faults()},
           {"per_minute", ledger.per_minute()},
           {"score", {r.teams[0].goals, r.teams[1].goals}}, {"power_failures", r.teams[0].power_failures + r.teams[1].power_failures},
           {"crashed", false}};
    } catch (const std::exception& e) {  // a match the stacks could not survive: a crash
      j = {{"crashed", true}, {"why", e.what()}};
    }
    return j.dump();
  });

  // The cut robot's windows that would have fallen in its cut are not played: say how many.
  const std::size_t dropped = competition_faults(static_cast<std::uint64_t>(power_match + 1), minutes * 60.0).size() + 1 -
                              config_of(power_match).faults.size();
  struct Row {
    std::size_t injected{0}, detected{0}, handled{0}, recovered_unseen{0}, unhandled{0}, layer_restarts{0}, stack_restarts{0};
    std::vector<std::int64_t> recovery;
  };
  std::map<std::string, Row> rows;
  std::array<std::size_t, kLedgerCounts> background{};
  std::array<std::size_t, kFaultKindCount> background_faults{};
  std::ostringstream faults_csv, minutes_csv;
  faults_csv << "match,seed,fault,kind,detected,recovered,recovery_cycles,events,layer_restarts,stack_restarts\n";
  minutes_csv << "minute";
  for (int k = 0; k < kLedgerCounts; ++k) minutes_csv << "," << ledger_count_name(static_cast<LedgerCount>(k));
  minutes_csv << "\n";
  int crashed = 0, power_failures = 0;
  std::string crashes;
  for (int i = 0; i < matches; ++i) {
    const json j = json::parse(results[static_cast<std::size_t>(i)]);
    if (j.at("crashed").get<bool>()) {
      ++crashed;
      crashes += "- match " + std::to_string(i + 1) + ": " + j.at("why").get<std::string>() + "\n";
      continue;
    }
    power_failures += j.at("power_failures").get<int>();
    for (const json& f : j.at("outcomes")) {
      Row& r = rows[f.at("label").get<std::string>()];
      const bool detected = f.at("detected").get<bool>(), recovered = f.at("recovered").get<bool>();
      ++r.injected;
      r.detected += detected;
      r.handled += detected && recovered;
      r.recovered_unseen += !detected && recovered;
      r.unhandled += !recovered;
      r.layer_restarts += f.at("layer_restarts").get<std::size_t>();
      r.stack_restarts += f.at("stack_restarts").get<std::size_t>();
      if (recovered) r.recovery.push_back(f.at("recovery_cycles").get<std::int64_t>());
      faults_csv << i + 1 << "," << i + 1 << "," << f.at("fault").get<std::string>() << "," << f.at("label").get<std::string>() << ","
                 << detected << "," << recovered << "," << f.at("recovery_cycles").get<std::int64_t>() << "," << f.at("events").get<std::size_t>()
                 << "," << f.at("layer_restarts").get<std::size_t>() << "," << f.at("stack_restarts").get<std::size_t>() << "\n";
    }
    const auto b = j.at("background").get<std::vector<std::size_t>>();
    for (int k = 0; k < kLedgerCounts; ++k) background[static_cast<std::size_t>(k)] += b.at(static_cast<std::size_t>(k));
    const auto bf = j.at("background_faults").get<std::vector<std::size_t>>();
    for (int k = 0; k < kFaultKindCount; ++k) background_faults[static_cast<std::size_t>(k)] += bf.at(static_cast<std::size_t>(k));
    const json& per_minute = j.at("per_minute");
    for (int minute = 0; minute < static_cast<int>(std::lround(minutes)); ++minute) {
      minutes_csv << i * static_cast<int>(std::lround(minutes)) + minute;
      for (int k = 0; k < kLedgerCounts; ++k)
        minutes_csv << ","
                    << (static_cast<std::size_t>(minute) < per_minute.size() ? per_minute[static_cast<std::size_t>(minute)][static_cast<std::size_t>(k)].get<std::size_t>()
                                                                           : 0u);
      minutes_csv << "\n";
    }
  }
  std::ostringstream table_csv, table_md;
  table_csv << "kind,injected,detected,handled,recovered_undetected,unhandled,layer_restarts,stack_restarts,recovery_p50_cycles,recovery_p99_cycles\n";
  table_md << "| injected fault | injected | detected | handled | recovered undetected | unhandled | layer restarts | stack restarts | "
              "recovery p50 (cycles) | recovery p99 |\n|---|---|---|---|---|---|---|---|---|---|\n";
  Row total;
  for (const auto& [label, r] : rows) {
    const double p50 = percentile(r.recovery, 0.5), p99 = percentile(r.recovery, 0.99);
    table_csv << label << "," << r.injected << "," << r.detected << "," << r.handled << "," << r.recovered_unseen << "," << r.unhandled << ","
              << r.layer_restarts << "," << r.stack_restarts << "," << (std::isfinite(p50) ? fixed_text(p50, 0) : "") << ","
              << (std::isfinite(p99) ? fixed_text(p99, 0) : "") << "\n";
    table_md << "| " << label << " | " << r.injected << " | " << r.detected << " | " << r.handled << " | " << r.recovered_unseen << " | "
             << r.unhandled << " | " << r.layer_restarts << " | " << r.stack_restarts << " | " << cycles_text(p50) << " | " << cycles_text(p99)
             << " |\n";
    total.injected += r.injected;
    total.detected += r.detected;
    total.handled += r.handled;
    total.recovered_unseen += r.recovered_unseen;
    total.unhandled += r.unhandled;
    total.layer_restarts += r.layer_restarts;
    total.stack_restarts += r.stack_restarts;
    total.recovery.insert(total.recovery.end(), r.recovery.begin(), r.recovery.end());
  }
  table_md << "| **all** | " << total.injected << " | " << total.detected << " | " << total.handled << " | " << total.recovered_unseen << " | "
           << total.unhandled << " | " << total.layer_restarts << " | " << total.stack_restarts << " | "
           << cycles_text(percentile(total.recovery, 0.5)) << " | " << cycles_text(percentile(total.recovery, 0.99)) << " |\n";
  write_file_atomically(dir + "/faults.csv", faults_csv.str());
  write_file_atomically(dir + "/table.csv", table_csv.str());
  write_file_atomically(dir + "/per-minute.csv", minutes_csv.str());
  std::string plot;
  for (const char* terminal : {"svg noenhanced size 1000,420\nset output 'fig6.1.svg'", "pngcairo noenhanced size 1000,420\nset output 'fig6.1.png'"})
    plot += std::string("set terminal ") + terminal +
            "\nset datafile separator ','\nset key above\nset logscale y\nset yrange [0.8:*]\nset xlabel 'minute of play'\n"
            "set ylabel 'events per minute (log)'\nset title 'Errors and exceptions over " + std::to_string(matches * static_cast<int>(std::lround(minutes))) +
            " minutes (both teams)'\nplot 'per-minute.csv' using 1:2 with impulses lc rgb '#9e9e9e' title 'fault reports', '' using 1:3 with points pt 7 ps 0.6 "
            "lc rgb '#c62828' title 'exceptions', '' using 1:5 with points pt 5 ps 0.5 lc rgb '#1565c0' title 'layer restarts', "
            "'' using 1:6 with points pt 9 ps 1.2 lc rgb '#000000' title 'stack restarts'\n";
  write_file_atomically(dir + "/fig6.1.gp", plot);
  const bool plotted = run_program({"gnuplot", "fig6.1.gp"}, dir) == 0;

  std::ostringstream readme;
  readme << "# Fig. 6.1: errors and exceptions over " << matches * static_cast<int>(std::lround(minutes)) << " minutes\n\n"
         << "Generated by `build/experiments/coulomb thesis fig6.1 --budget " << o.budget << " --jobs " << o.jobs << "`; do not edit by hand.\n\n"
         << "## The thesis\n\n> The system never crashed except for one time which was caused by the power source failure, where the "
            "whole system was shutdown due to battery damage. There were, of course, errors and system exceptions during the runtime "
            "but all of them were successfully handled except for the one mentioned earlier. In overall, Figure 6.1 illustrates the "
            "system performance in terms of errors and exceptions throughout totally 330 minutes runtime.\n\n"
         << "## Ours\n\n" << matches << " matches of " << fixed_text(minutes, 0) << " min, baseline against baseline, seeds 1 to " << matches
         << ", each with a competition-like fault schedule drawn from its seed on both teams (per team: two camera disconnects of "
            "1-5 s, two bursts of corrupt frames of 0.5-2 s, a motor-driver fault of 1-3 s, an intranet loss of 2-10 s, and one "
            "exception thrown inside each of the five layers; no two windows of one robot within a second), and one power failure: "
            "robot m3 of match " << power_match + 1 << " loses power at " << fixed_text(power.from, 0) << " s, its whole stack destroyed, "
            "and boots at " << fixed_text(power.to, 0) << " s from the checkpoint it wrote to disk ("
         << (dropped == 0 ? std::string("none of its scheduled windows fell within a second of the cut") :
                            std::to_string(dropped) + " of its scheduled windows within a second of the cut were dropped")
         << "). Every window is in `faults.csv` in "
            "the form `coulomb match --fault` takes, so any match can be replayed.\n\n"
         << table_md.str() << "\n"
         << "Events outside every injected window (the background: what the robots' sensors' noise and the game itself make the "
            "handlers report): " << background[0] << " fault reports, " << background[1] << " exceptions, " << background[2]
         << " missed heartbeats, " << background[3] << " layer restarts, " << background[4] << " stack restarts. The fault reports by kind:"
         << background_text(background_faults) << ". That is why a window counts as detected only by an event that answers "
            "its kind (below), not by any report in it.\n\n"
         << "Crashes: " << power_failures << " power failure" << (power_failures == 1 ? "" : "s") << " (planned, as the thesis's battery), "
         << crashed << " match" << (crashed == 1 ? "" : "es") << " ended by an exception no handler caught.\n"
         << crashes << "\n" << (plotted ? "![fig. 6.1](fig6.1.svg)\n\n" : "(gnuplot was missing: no figure)\n\n")
         << "## Definitions\n\n"
            "- **detected**: inside the window or up to 1 s after it, the robot's handler recorded an event that answers the "
            "fault's kind: a restart, escalation or missed heartbeat for any kind; for corrupt frames also a NaN, infinite or "
            "out-of-range report; for a motor fault a report on the motors or encoders; for an intranet loss one on the "
            "intranet; for an exception an exception in its layer; a power failure: the rebooted stack restored its checkpoint.\n"
            "- **recovered**: a healthy cycle came after the window's end (an exception: after its cycle) before the match ended; "
            "healthy = the robot has power, every layer's call succeeded and its camera sees something. **handled** = detected "
            "and recovered; **unhandled** = not recovered. **recovery** = cycles (30 Hz) from the window's end to that cycle.\n"
            "- A motor-driver fault or an intranet loss leaves every layer running and the camera seeing: it counts as recovered "
            "at once, whether or not anything noticed it; the *detected* column says whether the handler saw it.\n\n"
         << "## What differs from the thesis\n\n"
            "- Simulated matches with injected faults, not RoboCup 2010's hardware; the schedule is ours (the thesis gives no "
            "counts per fault kind), so the counts show what the Exception Handler does with each kind, not how often a real "
            "robot meets it.\n- The thesis's figure (an image) is not in our copy of the text: only its statement can be compared.\n\n"
         << "## Command\n\n```sh\nbuild/experiments/coulomb thesis fig6.1 --budget " << o.budget << " --jobs " << o.jobs << "\n```\n";
  write_file_atomically(dir + "/README.md", readme.str());
  std::ostringstream out;
  out << "fig6.1: " << total.injected << " faults injected in " << matches << " matches: " << total.detected << " detected, " << total.handled
      << " handled, " << total.unhandled << " unhandled; " << crashed << " crashed matches, " << power_failures << " power failure(s)\n"
      << "fig6.1: " << dir << "/ (faults.csv, table.csv, per-minute.csv, README.md" << (plotted ? ", fig6.1.svg, fig6.1.png" : "; gnuplot missing: no figure")
      << ")\n";
  return out.str();
}

}  // namespace

std::string thesis_command(const ThesisOptions& o) {
  budget_of(o.budget);
  if (o.figure == "fig6.2") return fig6_2(o);
  if (o.figure == "fig6.1") return fig6_1(o);
  if (o.figure == "fig3.3") return fig3_3(o);
  if (o.figure == "all") return fig3_3(o) + fig3_4(o) + fig6_1(o) + fig6_2(o);
  if (o.figure == "fig3.4") return fig3_4(o);
  throw std::invalid_argument("coulomb thesis regenerates fig3.3, fig3.4, fig6.1, fig6.2 or all, not '" + o.figure + "'");
}

}  // namespace coulomb
