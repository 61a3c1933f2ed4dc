#include "thesis_localization.h"

#include <algorithm>
#include <array>
#include <map>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/number_text.h"
#include "coulomb/core/splitmix.h"
#include "coulomb/env/localization_drill.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/env/scene_localization.h"
#include "coulomb/params/team_file.h"
#include "coulomb/predict/predict_layer.h"
#include "coulomb/protocol/names.h"
#include "coulomb/world/world_model_layer.h"
#include "run_program.h"
#include "worker_processes.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::array<double, 4> kDropouts = {0.0, 0.1, 0.3, 0.5};

struct DrillBudget {
  int seeds;
  std::vector<double> dropouts;
};

DrillBudget drill_budget(const std::string& budget) {
  if (budget == "full") return {100, {kDropouts.begin(), kDropouts.end()}};
  return {3, {0.0, 0.3}};
}

// Wilson's score interval for k successes in n: sound at 0 and n, where the normal one is not.
std::pair<double, double> wilson(int k, int n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.96, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string percent(double share) { return fixed_text(100.0 * share, 0) + " %"; }

std::string plot_figure(const std::string& dir, const std::string& name, const std::string& size, const std::string& body) {
  std::string plot;
  // `reset` after each terminal: the PNG pass must not inherit the SVG pass's last ranges.
  for (const std::string terminal : {"svg noenhanced size " + size + "\nset output '" + name + ".svg'",
                                     "pngcairo noenhanced size " + size + "\nset output '" + name + ".png'"})
    plot += "set terminal " + terminal + "\nreset\n" + body;
  write_file_atomically(dir + "/" + name + ".gp", plot);
  return run_program({"gnuplot", name + ".gp"}, dir) == 0 ? "![" + name + "](" + name + ".svg)\n\n" : "(gnuplot was missing: no figure)\n\n";
}

}  // namespace

std::string fig3_3(const ThesisOptions& o) {
  const DrillBudget b = drill_budget(o.budget);
  const std::string dir = o.out + "/fig3.3";
  fs::create_directories(dir);
  const SceneConfig scene = load_scene_config(o.scene);
  const TeamFile team = load_team_file(o.drills);
  struct Cell {
    Localization method;
    DrillTask task;
    double dropout;
  };
  std::vector<Cell> cells;
  for (int m = 0; m < kLocalizationCount; ++m)
    for (int t = 0; t < kDrillTaskCount; ++t)
      for (double d : b.dropouts) cells.push_back({static_cast<Localization>(m), static_cast<DrillTask>(t), d});
  const int runs = static_cast<int>(cells.size()) * b.seeds;
  const std::vector<std::string> results = run_in_worker_processes(runs, o.jobs, dir + "/.work", [&](int i) {
    const Cell& c = cells[static_cast<std::size_t>(i / b.seeds)];
    DrillConfig d;
    d.scene = scene;
    d.team = team;
    d.task = c.task;
    d.localization = c.method;
    d.landmark_dropout = c.dropout;
    d.seed = static_cast<std::uint64_t>(i % b.seeds + 1);
    const DrillResult r = run_drill(d);
    return json{{"success", r.success}, {"error", r.error}, {"seconds", r.seconds}, {"ready", r.decision_ready}, {"posed", r.posed},
                {"pose_error", r.pose_error}, {"heading_error", r.heading_error}, {"ball_lost", r.ball_lost}}
        .dump();
  });

  std::ostringstream raw, summary, table;
  // error: metres for follow-ball and go-to-position, seconds to the goal for dribble-to-goal.
  raw << "method,task,dropout,seed,success,error,seconds,decision_ready,posed,pose_error_m,heading_error_deg,ball_lost\n";
  summary << "method,task,dropout,runs,successes,success_rate,ci_low,ci_high,mean_error,mean_pose_error_m,posed,decision_ready\n";
  table << "| task | landmark dropout |";
  for (int m = 0; m < kLocalizationCount; ++m) table << " " << to_string(static_cast<Localization>(m)) << " |";
  table << "\n|---|---|";
  for (int m = 0; m < kLocalizationCount; ++m) table << "---|";
  table << "\n";
  // success[method][task][dropout] for the table and the figure.
  std::map<std::tuple<int, int, double>, std::string> cell_text;
  std::map<std::tuple<int, int, double>, double> cell_rate;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    int ok = 0;
    double error = 0.0, pose = 0.0, ready = 0.0, posed_share = 0.0;
    int posed = 0;
    for (int s = 0; s < b.seeds; ++s) {
      const json j = json::parse(results[c * static_cast<std::size_t>(b.seeds) + static_cast<std::size_t>(s)]);
      const bool success = j.at("success").get<bool>();
      ok += success;
      error += j.at("error").get<double>();
      ready += j.at("ready").get<double>();
      posed_share += j.at("posed").get<double>();
      const double pe = j.at("pose_error").get<double>();
      if (pe >= 0.0) {
        pose += pe;
        ++posed;
      }
      raw << to_string(cell.method) << "," << to_string(cell.task) << "," << fixed_text(cell.dropout, 2) << "," << s + 1 << "," << success
          << "," << fixed_text(j.at("error").get<double>(), 4) << "," << fixed_text(j.at("seconds").get<double>(), 3) << ","
          << fixed_text(j.at("ready").get<double>(), 4) << "," << fixed_text(j.at("posed").get<double>(), 4) << "," << (pe >= 0.0 ? fixed_text(pe, 4) : "") << ","
          << (pe >= 0.0 ? fixed_text(j.at("heading_error").get<double>(), 3) : "") << "," << j.at("ball_lost").get<bool>() << "\n";
    }
    const auto [lo, hi] = wilson(ok, b.seeds);
    const double rate = static_cast<double>(ok) / b.seeds;
    summary << to_string(cell.method) << "," << to_string(cell.task) << "," << fixed_text(cell.dropout, 2) << "," << b.seeds << "," << ok
            << "," << fixed_text(rate, 4) << "," << fixed_text(lo, 4) << "," << fixed_text(hi, 4) << "," << fixed_text(error / b.seeds, 4)
            << "," << (posed > 0 ? fixed_text(pose / posed, 4) : "") << "," << fixed_text(posed_share / b.seeds, 4) << ","
            << fixed_text(ready / b.seeds, 4) << "\n";
    const auto key = std::make_tuple(static_cast<int>(cell.method), static_cast<int>(cell.task), cell.dropout);
    cell_rate[key] = rate;
    cell_text[key] = percent(rate) + " [" + fixed_text(100.0 * lo, 0) + ", " + fixed_text(100.0 * hi, 0) + "], " +
                     fixed_text(error / b.seeds, 2) + (cell.task == DrillTask::DribbleToGoal ? " s" : " m");
  }
  for (int t = 0; t < kDrillTaskCount; ++t)
    for (double d : b.dropouts) {
      table << "| " << to_string(static_cast<DrillTask>(t)) << " | " << percent(d) << " |";
      for (int m = 0; m < kLocalizationCount; ++m) table << " " << cell_text[std::make_tuple(m, t, d)] << " |";
      table << "\n";
    }
  write_file_atomically(dir + "/drills.csv", raw.str());
  write_file_atomically(dir + "/summary.csv", summary.str());
  // The figure: success rate per task and method, one panel per dropout rate.
  std::ostringstream data;
  for (double d : b.dropouts) {
    data << "# dropout " << fixed_text(d, 2) << "\n";
    for (int t = 0; t < kDrillTaskCount; ++t) {
      data << to_string(static_cast<DrillTask>(t));
      for (int m = 0; m < kLocalizationCount; ++m) data << " " << fixed_text(100.0 * cell_rate[std::make_tuple(m, t, d)], 2);
      data << "\n";
    }
    data << "\n\n";
  }
  write_file_atomically(dir + "/fig3.3.dat", data.str());
  std::ostringstream body;
  body << "set style data histograms\nset style histogram cluster gap 1\nset style fill solid 0.85 border -1\nset yrange [0:105]\n"
          "set ylabel 'success (%)'\nset xtics font ',9'\nset key above\nset multiplot layout "
       << (b.dropouts.size() + 1) / 2 << ",2\n";
  for (std::size_t k = 0; k < b.dropouts.size(); ++k) {
    body << "set title 'landmark dropout " << percent(b.dropouts[k]) << "'\n";
    body << "plot 'fig3.3.dat' index " << k << " using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index " << k
         << " using 3 title 'two-flag' lc rgb '#ef6c00', '' index " << k << " using 4 title 'trilateration' lc rgb '#6a1b9a', '' index "
         << k << " using 5 title 'particle-filter' lc rgb '#2e7d32'\n";
  }
  body << "unset multiplot\n";
  const std::string figure = plot_figure(dir, "fig3.3", "1000,800", body.str());
  const DrillCriteria k;
  std::ostringstream md;
  md << "# Fig. 3.3 — ARPL against three absolute localization methods, on the thesis's three tasks\n\n"
     << "Generated by `build/experiments/coulomb thesis fig3.3 --budget " << o.budget << " --jobs " << o.jobs
     << "`; do not edit by hand.\n\n"
     << "## The thesis's statement\n\n"
     << "> The agent's performance is better for the first two tasks: \"ball tracking\" and \"goto goal\" while, on the other hand, the "
        "accuracy in \"goto position\" is only 60%. (§3.2)\n\n"
     << "## Ours\n\n"
     << "Success rate [95 % Wilson interval] and the mean error (follow-ball: the robot's mean distance from the ball; "
        "dribble-to-goal: the seconds to the goal, the time limit for a failure; go-to-position: the final distance from the "
        "target), over "
     << b.seeds << " seeds per cell:\n\n"
     << table.str() << "\n" << figure
     << "## What was run\n\n"
     << "One robot alone on the MuJoCo field of `" << o.scene << "`, its whole agent stack with the drill team `" << o.drills
     << "`. Only the World Model layer's localization differs between the columns (`<world-model localization=...>`): the tree, "
        "the charges and the fields are the same.\n\n"
     << "- **arpl**: every object as vision measures it, relative to the agent, tracked by Predict (today's world model).\n"
     << "- **two-flag** (fig. 3.2): the pose from the two nearest point landmarks (goal centres, corners, the centre mark), "
        "dead-reckoned by odometry between fixes.\n"
     << "- **trilateration**: least squares on the ranges to every point landmark seen (three at least), the heading from their "
        "bearings; odometry between fixes.\n"
     << "- **particle-filter**: Monte Carlo localization with " << LocalizationConfig{}.particles
     << " particles on the point landmarks and the field-line points, with sensor resetting.\n\n"
     << "Under the absolute methods the landmarks are placed from the field map through the pose and the ball is tracked in field "
        "coordinates, then both are expressed in the agent frame the tree reads; before the first fix the world is empty.\n\n"
     << "Landmark dropout: each of the 14 landmarks vision reports (goal posts, the five lines' nearest points, corners, centre "
        "mark) is hidden that share of the time, in spells of 1 s on average, on top of the scene's own "
     << percent(scene.vision.dropout)
     << " per-frame dropout and noise. Every method sees the same start, ball path, target and generators for a seed.\n\n"
     << "## Success criteria\n\n"
     << "- **follow-ball**: a ball on a scripted 1:2 Lissajous path 7 m long and 4 m wide (1.4 m/s on average, 2.1 m/s at most) for " << fixed_text(k.follow_seconds, 0)
     << " s; success when, after " << fixed_text(k.follow_settle, 0) << " s, the robot's centre is within "
     << fixed_text(k.follow_radius, 1) << " m of the ball in at least " << percent(k.follow_share)
     << " of the cycles. Error: the mean distance after the settling time.\n"
     << "- **dribble-to-goal**: from a random pose in the own half, ball in the handler; success when the ball is within "
     << fixed_text(k.dribble_radius, 1) << " m of the opponent goal's centre within " << fixed_text(k.dribble_seconds, 0)
     << " s, never lost. Error: the seconds it took (the limit for a failure).\n"
     << "- **go-to-position**: a random field point at least 3 m from a random start, given as a point " << "`drill.depth` m from the "
        "own goal toward the centre mark and `drill.width` m to the left (the tree's virtual point); success when the robot's "
        "centre is within "
     << fixed_text(k.position_radius, 1) << " m of it after " << fixed_text(k.position_seconds, 0)
     << " s. Error: that final distance.\n\n"
     << "## Files\n\n- `drills.csv`: every run; `posed` is the share of cycles with a valid absolute pose and `pose_error_m` the mean "
        "distance of that pose from the truth over those cycles (empty for ARPL, which has no pose)\n"
        "- `summary.csv`: per cell, with the interval\n- `fig3.3.svg`, `fig3.3.png`, `fig3.3.gp`, `fig3.3.dat`\n\n"
     << "## Command\n\n```sh\nbuild/experiments/coulomb thesis fig3.3 --budget " << o.budget << " --jobs " << o.jobs << "\n```\n";
  write_file_atomically(dir + "/README.md", md.str());
  std::ostringstream out;
  out << "fig3.3: " << runs << " drills (" << kLocalizationCount << " world models x " << kDrillTaskCount << " tasks x "
      << b.dropouts.size() << " dropout rates x " << b.seeds << " seeds)\n";
  for (int t = 0; t < kDrillTaskCount; ++t)
    for (double d : b.dropouts) {
      out << "  " << to_string(static_cast<DrillTask>(t)) << " at " << percent(d) << " dropout:";
      for (int m = 0; m < kLocalizationCount; ++m) out << " " << to_string(static_cast<Localization>(m)) << " " << percent(cell_rate[std::make_tuple(m, t, d)]);
      out << "\n";
    }
  out << "fig3.3: " << dir << "/ (drills.csv, summary.csv, README.md)\n";
  return out.str();
}

// The World Model layer's update alone, per recorded frame: `repeats` passes over the frames,
// the fastest pass kept (the machine's noise only ever adds time).
struct FrameTiming {
  double micros_per_frame{0.0};
  double decision_ready{0.0};
};

// Each drill's frames go into a fresh layer, as the robot's layer started with that drill.
FrameTiming time_world_model(const std::vector<std::vector<WorldModelInput>>& drills, const WorldModelConfig& config,
                             const ArplScale& scale, int strategies, int repeats) {
  FrameTiming out;
  double best = 1e300;
  std::size_t frames = 0;
  for (const auto& d : drills) frames += d.size();
  for (int r = 0; r < repeats; ++r) {
    std::int64_t ready = 0;
    double seconds = 0.0;
    for (const std::vector<WorldModelInput>& drill : drills) {
      WorldModelLayer layer(config, scale, Role::Player, 0, strategies);
      const auto start = std::chrono::steady_clock::now();
      for (const WorldModelInput& f : drill) {
        const ArplWorld& w = layer.update(f.observation, f.prediction);
        // What the shipped tree reads first: the ball and both goals.
        ready += w.object(ObjectKind::Ball).known() && w.object(ObjectKind::OwnGoal).known() && w.object(ObjectKind::OppGoal).known();
      }
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    best = std::min(best, seconds);
    out.decision_ready = frames == 0 ? 0.0 : static_cast<double>(ready) / static_cast<double>(frames);
  }
  out.micros_per_frame = frames == 0 ? 0.0 : 1e6 * best / static_cast<double>(frames);
  return out;
}

std::string fig3_4(const ThesisOptions& o) {
  const bool full = o.budget == "full";
  const int seeds = full ? 10 : 1, repeats = full ? 7 : 2;
  const std::vector<double> dropouts = full ? std::vector<double>(kDropouts.begin(), kDropouts.end()) : std::vector<double>{0.0, 0.3};
  const std::string dir = o.out + "/fig3.4";
  fs::create_directories(dir);
  const SceneConfig scene = load_scene_config(o.scene);
  const TeamFile team = load_team_file(o.drills);
  const ArplScale scale(team.theta.arpl(ArplParam::Tangent), team.theta.arpl(ArplParam::Farthest));
  std::ostringstream csv, table;
  csv << "method,dropout,frames,micros_per_frame,frames_per_second,decision_ready\n";
  table << "| landmark dropout | frames |";
  for (int m = 0; m < kLocalizationCount; ++m) table << " " << to_string(static_cast<Localization>(m)) << " |";
  table << "\n|---|---|";
  for (int m = 0; m < kLocalizationCount; ++m) table << "---|";
  table << "\n";
  std::ostringstream data;
  std::map<std::pair<int, double>, FrameTiming> timings;
  std::size_t frame_total = 0;
  for (double d : dropouts) {
    // The frames: what one robot's World Model layer received while following the ball under
    // ARPL, seeds 1..n; every method is given exactly these.
    std::vector<std::vector<WorldModelInput>> drills;
    std::size_t frames = 0;
    for (int s = 1; s <= seeds; ++s) {
      DrillConfig c;
      c.scene = scene;
      c.team = team;
      c.task = DrillTask::FollowBall;
      c.landmark_dropout = d;
      c.seed = static_cast<std::uint64_t>(s);
      run_drill(c, &drills.emplace_back());
      frames += drills.back().size();
    }
    frame_total = frames;
    table << "| " << percent(d) << " | " << frames << " |";
    data << fixed_text(100.0 * d, 0) << "%";  // one gnuplot column: no space
    for (int m = 0; m < kLocalizationCount; ++m) {
      WorldModelConfig config;
      config.localization = scene_localization(scene, static_cast<Localization>(m));
      const FrameTiming t = time_world_model(drills, config, scale, static_cast<int>(team.theta.strategies().size()), repeats);
      timings[{m, d}] = t;
      csv << to_string(static_cast<Localization>(m)) << "," << fixed_text(d, 2) << "," << frames << ","
          << fixed_text(t.micros_per_frame, 3) << "," << fixed_text(1e6 / t.micros_per_frame, 0) << "," << fixed_text(t.decision_ready, 4)
          << "\n";
      table << " " << fixed_text(t.micros_per_frame, 2) << " µs, " << percent(t.decision_ready) << " ready |";
      data << " " << fixed_text(1e6 / t.micros_per_frame, 1) << " " << fixed_text(100.0 * t.decision_ready, 2);
    }
    table << "\n";
    data << "\n";
  }
  write_file_atomically(dir + "/fig3.4.csv", csv.str());
  write_file_atomically(dir + "/fig3.4.dat", data.str());
  const std::string figure = plot_figure(
      dir, "fig3.4", "1000,440",
      "set style data histograms\nset style histogram cluster gap 1\nset style fill solid 0.85 border -1\nset key above\n"
      "set multiplot layout 1,2\nset title 'world-model frames per second (one core)'\nset logscale y\nset yrange [1000:*]\n"
      "set ylabel 'frames/s'\n"
      "plot 'fig3.4.dat' using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' using 4 title 'two-flag' lc rgb '#ef6c00', '' using 6 "
      "title 'trilateration' lc rgb '#6a1b9a', '' using 8 title 'particle-filter' lc rgb '#2e7d32'\n"
      "unset logscale y\nset title 'decision-ready frames'\nset ylabel '%'\nset yrange [0:105]\nset xlabel 'landmark dropout'\n"
      "plot 'fig3.4.dat' using 3:xtic(1) title 'arpl' lc rgb '#1565c0', '' using 5 title 'two-flag' lc rgb '#ef6c00', '' using 7 "
      "title 'trilateration' lc rgb '#6a1b9a', '' using 9 title 'particle-filter' lc rgb '#2e7d32'\nunset multiplot\n");
  std::ostringstream md;
  md << "# Fig. 3.4 — data processing: ARPL against absolute positioning\n\n"
     << "Generated by `build/experiments/coulomb thesis fig3.4 --budget " << o.budget << "`; do not edit by hand.\n\n"
     << "## The thesis's statement\n\n"
     << "> Figure 3.4 depicts better performance of image processing and data fusion using Agent Relative Polar Localization "
        "compared to a traditional method of using three points for localization. The less number of vision frames per second "
        "using the traditional method is due to the fact that this and the similar methods require more calculations. (§3.2)\n\n"
     << "## Ours\n\n"
     << "The World Model layer's update per vision frame (the fastest of " << repeats
     << " passes over the same frames, one core of this machine), and the share of frames after which the world knows the ball "
        "and both goals (what the shipped tree reads first):\n\n"
     << table.str() << "\n" << figure
     << "## What was measured\n\n"
     << "The frames are what one robot's World Model layer received in the follow-ball drill of fig. 3.3 under ARPL (seeds 1.." << seeds
     << ", each landmark hidden that share of the time in 1 s spells): Transfer's observation and Predict's tracks of every "
        "cycle, recorded, then replayed drill by drill into a fresh World Model layer of each method. Every method processes "
        "identical input. "
        "Transfer and Predict are not timed: they run the same for every method. The time includes the layer's own work "
        "besides placing the world (the ball owner, pass target, field bounds), the same for all.\n\n"
     << "`build/bench/world_model_bench` (Google Benchmark) times the same update on synthetic frames for the speed check.\n\n"
     << "## Command\n\n```sh\nbuild/experiments/coulomb thesis fig3.4 --budget " << o.budget << "\n```\n";
  write_file_atomically(dir + "/README.md", md.str());
  std::ostringstream out;
  out << "fig3.4: " << frame_total << " frames per dropout rate, world-model update per frame:";
  for (int m = 0; m < kLocalizationCount; ++m)
    out << " " << to_string(static_cast<Localization>(m)) << " " << fixed_text(timings[{m, dropouts.front()}].micros_per_frame, 2) << " µs";
  out << "\nfig3.4: " << dir << "/ (fig3.4.csv, README.md)\n";
  return out.str();
}

}  // namespace coulomb
