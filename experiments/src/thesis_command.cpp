#include "thesis_command.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "audit_command.h"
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

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return json::parse(in);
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
    for (const char* learner : {"cmaes", "soccer-mdp", "error-correction", "actor-critic"}) {
      const std::string file = o.reference + "/" + learner + "-vs-baseline/params.xml";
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
          << " | " << fixed(s.at("mean_regret").get<double>(), 4) << " |\n";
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
      std::to_string(b.matches) + " seeded matches of " + fixed(b.minutes, 1) +
      " min against the baseline (seeds 1 to " + std::to_string(b.matches) +
      ", the audited team at home). At each, the whole match state is branched (MuJoCo's data, every agent stack, both base "
      "stations, the referee, every generator) and every Local decision of the robot's strategy block is forced in place of "
      "the tree's for as long as the tree keeps its own decision, at most " + fixed(b.horizon, 1) + " s; the value is the "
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
      "- The reference learners' teams were trained before the game became MSL-realistic (results/reference/README.md); "
      "where they load at all, their audits show where their θ changes the decisions' values on today's game, not how "
      "well they learned.\n\n"
      "## Commands\n\n```sh\n" + commands.str() + "```\n";
  write_file_atomically(dir + "/README.md", readme);
  if (!skipped.empty()) out << "not audited (see README.md):\n" << skipped;
  out << "fig6.2: " << dir << "/ (fig6.2.csv, README.md" << (plotted ? ", fig6.2.svg, fig6.2.png" : "; gnuplot missing: no figure") << ")\n";
  return out.str();
}

}  // namespace

std::string thesis_command(const ThesisOptions& o) {
  budget_of(o.budget);
  if (o.figure == "fig6.2") return fig6_2(o);
  throw std::invalid_argument("coulomb thesis regenerates fig6.2 so far, not '" + o.figure +
                              "' (fig. 3.3, 3.4 and 6.1 are not built yet)");
}

}  // namespace coulomb
