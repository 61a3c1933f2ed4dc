// The coulomb command line. Every command writes its whole output only once it has
// succeeded; bad input gets one line naming file and line, and a non-zero exit.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>

#include "coulomb/core/errors.h"
#include "coulomb/decision/tree.h"
#include "coulomb/params/team_file.h"
#include "coulomb/core/atomic_write.h"
#include "coulomb/env/mjcf.h"
#include "audit_command.h"
#include "bench_match.h"
#include "serve_command.h"
#include "export_command.h"
#include "render_command.h"
#include "replay_html.h"
#include "explain.h"
#include "evaluate_command.h"
#include "match_command.h"
#include "train_command.h"
#include "mdp_command.h"
#include "stats_command.h"
#include "thesis_command.h"
#include "data_path.h"
#include "check_command.h"
#include "coulomb/bundle/manifest.h"
#include "coulomb/learning/experiment.h"
#include "run_program.h"
#include "report_command.h"
#include "run_registry.h"
#include "mpi_matches.h"
#include "sweep_command.h"

namespace {

// CLI11's PositiveNumber lets NaN through (every comparison with it is false).
const CLI::Validator kFinitePositive(
    [](std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0)
        return std::string("must be a finite number above 0, not '") + text + "'";
      return std::string();
    },
    "POSITIVE");

// A seed is 0 .. 2^64-1 written in decimal: "-1" would wrap, and larger values saturate.
const CLI::Validator kSeed(
    [](std::string& text) {
      const bool digits = !text.empty() && text.size() <= 20 &&
                          std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!digits || (text.size() == 20 && text > "18446744073709551615"))
        return std::string("a seed is a whole number from 0 to 18446744073709551615, not '") + text + "'";
      return std::string();
    },
    "SEED");

// The experiment file's SHA-256 for the registry; "" when it cannot be read whole (the run
// itself has read it: the registry must not refuse what the run accepts).
std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    bytes.append(buf, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > (std::size_t{64} << 20)) return "";
  }
  return in.bad() ? "" : coulomb::sha256_hex(bytes);
}

// The seeds a training plays, as its summary.json will say them, and its learner's seed.
std::string training_seeds(const coulomb::ExperimentConfig& e, const std::string& budget) {
  const auto b = e.budgets.find(budget);
  const coulomb::TrainingSeeds s = coulomb::training_seed_blocks(e, b != e.budgets.end() ? b->second : 0);
  auto range = [](const coulomb::SeedBlock& block) { return std::to_string(block.first) + ".." + std::to_string(block.last()); };
  std::string text = range(s.training);
  if (s.reevaluation.count > 0) text += ", re-evaluation " + range(s.reevaluation);
  if (s.confirmation.count > 0) text += ", confirmation " + range(s.confirmation);
  return text + ", learner seed " + std::to_string(e.seed);
}

// A command that refuses its input once its row is written (a --resume folder that is no
// run's, a tree that does not load) leaves no row: bad input writes nothing. `refusing` says
// whether the command is still at its input: a training that made its folder has run, and
// ends `failed` whatever stops it.
template <typename Body, typename Refusing>
void refused_input_leaves_no_row(coulomb::RegisteredRun& run, Body&& body, Refusing&& refusing) {
  try {
    body();
  } catch (const coulomb::ConfigError&) {
    if (refusing()) run.discard();
    throw;
  } catch (const std::invalid_argument&) {
    if (refusing()) run.discard();
    throw;
  }
}

}  // namespace

namespace {
int run_command(int argc, char** argv);
}  // namespace

int main(int argc, char** argv) {
  // Under mpirun every rank starts here: rank 0 runs the command, the others play the matches
  // it hands out (mpi_matches.h).
  std::optional<coulomb::MpiSession> mpi;
  try {
    mpi.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 1;
  }
  if (mpi->active() && !mpi->coordinator()) {
    try {
      return mpi->serve();
    } catch (const std::exception& e) {
      mpi->abort("rank " + std::to_string(mpi->rank()) + ": " + e.what());
    }
  }
  return run_command(argc, argv);
}

namespace {
int run_command(int argc, char** argv) {
  CLI::App app{"coulomb: layered multi-agent robot soccer (RoboCup MSL) research platform"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("coulomb ") + COULOMB_VERSION);
  app.option_defaults()->always_capture_default();  // --help shows every default

  coulomb::ExplainOptions explain;
  CLI::App* explain_cmd = app.add_subcommand("explain", "Run one agent cycle on a snapshot and show every step");
  explain_cmd->add_option("--team", explain.team_path, "Team file (θ + tree)")->required();
  explain_cmd->add_option("--snapshot", explain.snapshot_path, "Snapshot of one cycle's percepts")
      ->required();
  explain_cmd->add_flag("--json", explain.json, "Print one JSON document");

  std::string tree_team;
  CLI::App* tree_cmd = app.add_subcommand("tree", "Print a team's decision tree as a Graphviz DOT graph");
  tree_cmd->add_option("--team", tree_team, "Team file")->required();

  // The shipped scene, found from any folder (data_path.h) when --scene is not given.
  const std::string default_scene = coulomb::default_data_file("configs/scenes/msl.xml");
  std::string scene_path = default_scene, scene_out;
  CLI::App* scene_cmd = app.add_subcommand("scene", "Write the generated MuJoCo model (MJCF) of a scene");
  scene_cmd->add_option("--scene", scene_path, "Scene file");
  scene_cmd->add_option("--out", scene_out, "MJCF file to write")->required();

  coulomb::MatchOptions match;
  match.scene = default_scene;
  CLI::App* match_cmd = app.add_subcommand("match", "Play a headless match and print the score and statistics");
  match_cmd->add_option("--home", match.home, "Home team file (plays Magenta)")->required();
  match_cmd->add_option("--away", match.away, "Away team file (plays Cyan)")->required();
  match_cmd->add_option("--scene", match.scene, "Scene file");
  match_cmd->add_option("--seed", match.seed, "Seed of every random draw")->check(kSeed);
  match_cmd->add_option("--minutes", match.minutes, "Match length (both halves); default two scene halves")
      ->check(kFinitePositive);
  match_cmd->add_option("--log", match.log, "Replay log to write (JSON lines)");
  match_cmd->add_flag("--quiet", match.quiet, "Print only the score line");
  match_cmd->add_option("--fault", match.faults,
                        "Inject a fault: camera-loss|corrupt-vision|motor-fault|intranet-loss:ROBOT:FROM-TO or "
                        "exception:ROBOT:LAYER:FROM-TO (ROBOT m1..m5, c1..c5, all)");

  coulomb::ServeOptions serving;
  serving.match.scene = default_scene;
  CLI::App* serve_cmd = app.add_subcommand(
      "serve", "Play a match whose ten robots are coulomb-robot processes, stepped in lockstep over loopback (or in real time)");
  serve_cmd->add_option("--home", serving.match.home, "Home team file (plays Magenta)")->required();
  serve_cmd->add_option("--away", serving.match.away, "Away team file (plays Cyan)")->required();
  serve_cmd->add_option("--scene", serving.match.scene, "Scene file");
  serve_cmd->add_option("--seed", serving.match.seed, "Seed of every random draw")->check(kSeed);
  serve_cmd->add_option("--minutes", serving.match.minutes, "Match length (both halves); default two scene halves")
      ->check(kFinitePositive);
  serve_cmd->add_option("--log", serving.match.log, "Replay log to write (JSON lines)");
  serve_cmd->add_flag("--quiet", serving.match.quiet, "Print only the score line");
  serve_cmd->add_option("--fault", serving.match.faults,
                        "Inject a fault the simulator plays: camera-loss|motor-fault|intranet-loss:ROBOT:FROM-TO");
  serve_cmd->add_option("--robots", serving.robots, "Folder for the robot files (m1.xml .. c5.xml), the base-station files and the team keys")
      ->required();
  serve_cmd->add_option("--address", serving.address, "IPv4 address of every socket (loopback by default)");
  serve_cmd->add_option("--deadline", serving.deadline, "Seconds a cycle waits for a robot before its command is lost")
      ->check(kFinitePositive);
  serve_cmd->add_option("--start-timeout", serving.start_timeout, "Seconds to wait for all ten robots and both base stations to come up")
      ->check(kFinitePositive);
  bool no_checkpoints = false;
  serve_cmd->add_flag("--no-checkpoints", no_checkpoints, "The robots keep their checkpoints in memory, not in files");
  serve_cmd->add_flag("--realtime", serving.realtime,
                      "Real time (1x): the robots on their own clocks, a cycle every control period of wall time");

  coulomb::StatsOptions stats;
  CLI::App* stats_cmd = app.add_subcommand("stats", "Soccer measures of replay logs: goals by kind, shots, passes, fouls, restarts, kinematics");
  stats_cmd->add_option("logs", stats.logs, "Replay logs written by coulomb match --log")->required();
  stats_cmd->add_flag("--json", stats.json, "Print one JSON document");
  stats_cmd->add_flag("--csv", stats.csv, "Print CSV");
  stats_cmd->add_flag("--goals", stats.goals, "Also list every goal: log#t=SECONDS&sel=ROBOT, kind, last touch");

  std::string replay_log, replay_out;
  CLI::App* replay_cmd = app.add_subcommand("replay", "Turn a replay log into a self-contained HTML viewer");
  replay_cmd->add_option("log", replay_log, "Replay log written by coulomb match --log")->required();
  replay_cmd->add_option("--html", replay_out, "HTML file to write")->required();

  coulomb::RenderCommandOptions render;
  render.scene = default_scene;
  CLI::App* render_cmd = app.add_subcommand("render", "Render a replay log to video (OSMesa offscreen + ffmpeg)");
  render_cmd->add_option("log", render.log, "Replay log")->required();
  auto* render_out = render_cmd->add_option("--out", render.out, "MP4 file to write");
  auto* render_frames = render_cmd->add_option("--frames", render.frames_dir, "Folder for a PNG sequence instead");
  render_out->excludes(render_frames);
  render_cmd->add_option("--scene", render.scene, "Scene the log was recorded in");
  render_cmd->add_option("--every", render.every, "Render every n-th cycle")->check(CLI::PositiveNumber);
  render_cmd->add_option("--width", render.width, "Width in pixels (<= 1280)")->check(CLI::Range(16, 1280));
  render_cmd->add_option("--height", render.height, "Height in pixels (<= 720)")->check(CLI::Range(16, 720));

  coulomb::MdpCommandOptions mdp;
  CLI::App* mdp_cmd = app.add_subcommand("mdp", "Finite Markov decision processes");
  mdp_cmd->require_subcommand(1);
  CLI::App* mdp_solve_cmd = mdp_cmd->add_subcommand("solve", "Value iteration (eq. 4.1, 4.2), policy evaluation or Q-learning");
  mdp_solve_cmd->add_option("file", mdp.file, "MDP file (configs/README.md)")->required();
  mdp_solve_cmd->add_option("--method", mdp.method, "value-iteration | policy-evaluation | q-learning");
  mdp_solve_cmd->add_option("--gamma", mdp.gamma, "Discount, 0 < gamma < 1 (default: the file's)");
  mdp_solve_cmd->add_option("--policy", mdp.policy, "For policy-evaluation: uniform or a policy file");
  mdp_solve_cmd->add_option("--episodes", mdp.episodes, "Q-learning episodes")->check(CLI::PositiveNumber);
  mdp_solve_cmd->add_option("--seed", mdp.seed, "Q-learning seed")->check(kSeed);
  mdp_solve_cmd->add_option("--tolerance", mdp.tolerance, "Stop when a sweep changes no value by more")->check(kFinitePositive);
  mdp_solve_cmd->add_flag("--json", mdp.json, "Print V, Q and pi as one JSON document");

  coulomb::EvaluateOptions evaluation;
  evaluation.scene = default_scene;
  CLI::App* evaluate_cmd = app.add_subcommand("evaluate", "Candidate vs baseline over paired seeds, or a league table");
  evaluate_cmd->add_option("--candidate", evaluation.candidate, "Team file under test");
  evaluate_cmd->add_option("--baseline", evaluation.baseline, "Team file to compare with");
  evaluate_cmd->add_option("--league", evaluation.league, "Several team files: round robin with Bradley-Terry ratings");
  evaluate_cmd->add_option("--matches", evaluation.matches, "Matches per pairing (even: each seed twice, sides swapped)");
  evaluate_cmd->add_option("--jobs", evaluation.jobs, "Matches in parallel (processes)")->check(CLI::Range(1, 64));
  evaluate_cmd->add_option("--seed", evaluation.seed, "First seed (keep evaluation seeds apart from training seeds)")->check(kSeed);
  evaluate_cmd->add_option("--minutes", evaluation.minutes, "Length of each match")->check(kFinitePositive);
  evaluate_cmd->add_option("--scene", evaluation.scene, "Scene file");
  evaluate_cmd->add_option("--csv", evaluation.csv, "Write one CSV row per match");

  coulomb::AuditOptions auditing;
  auditing.scene = default_scene;
  CLI::App* audit_cmd = app.add_subcommand(
      "audit", "Judge sampled decisions against every alternative, each played from a branch of the match (thesis fig. 6.2)");
  audit_cmd->add_option("--team", auditing.team, "Team file whose field players' decisions are judged (plays home)")->required();
  audit_cmd->add_option("--opponent", auditing.opponent, "Team file it plays against")->required();
  audit_cmd->add_option("--matches", auditing.matches, "Matches the decisions are drawn from")->check(CLI::Range(1, 1000));
  audit_cmd->add_option("--decisions", auditing.decisions, "Decisions drawn uniformly from them")->check(CLI::Range(1, 100000));
  audit_cmd->add_option("--seed", auditing.seed, "First match seed; also draws the decisions and the noise seeds")->check(kSeed);
  audit_cmd->add_option("--minutes", auditing.minutes, "Length of each match")->check(kFinitePositive);
  audit_cmd->add_option("--horizon", auditing.horizon, "Seconds of play that value an alternative")->check(kFinitePositive);
  audit_cmd->add_option("--noise-seeds", auditing.noise_seeds, "Noise seeds per alternative (the first: the match's own)")
      ->check(CLI::Range(1, 20));
  audit_cmd->add_option("--margin", auditing.margin, "Within this of the best value a decision is acceptable");
  audit_cmd->add_option("--jobs", auditing.jobs, "Matches in parallel (processes)")->check(CLI::Range(1, 64));
  audit_cmd->add_option("--scene", auditing.scene, "Scene file");
  bool audit_no_replays = false;
  audit_cmd->add_flag("--no-replays", audit_no_replays, "Write no replays of the poor decisions");
  audit_cmd->add_option("--out", auditing.out, "Folder for the CSVs, the figure and index.html")->required();

  coulomb::ThesisOptions thesis;
  thesis.scene = default_scene;
  thesis.baseline = coulomb::default_data_file("configs/teams/baseline.xml");
  thesis.drills = coulomb::default_data_file("configs/teams/localization-drills.xml");
  CLI::App* thesis_cmd = app.add_subcommand("thesis", "Regenerate one of the thesis's result figures: CSV, gnuplot figure and README.md");
  thesis_cmd->add_option("figure", thesis.figure, "fig3.3 (ARPL against absolute localization on three tasks), fig3.4 (world-model time per frame), fig6.1 (faults over 330 minutes), fig6.2 (decisions judged) or all")->required();
  thesis_cmd->add_option("--budget", thesis.budget, "short (a minute or two) or full (what results/thesis holds)")
      ->check(CLI::IsMember({"short", "full"}));
  thesis_cmd->add_option("--jobs", thesis.jobs, "Matches in parallel (processes)")->check(CLI::Range(1, 64));
  thesis_cmd->add_option("--out", thesis.out, "Folder the figure's folder goes in");
  thesis_cmd->add_option("--reference", thesis.reference, "Folder of the reference learners' runs");

  coulomb::TrainOptions training;
  CLI::App* train_cmd = app.add_subcommand("train", "Run a learning experiment headless");
  train_cmd->add_option("experiment", training.experiment, "Experiment file (configs/experiments/)")->required();
  train_cmd->add_option("--jobs", training.jobs, "CMA-ES: matches of an evaluation in parallel (processes); online learners learn in one match at a time")->check(CLI::Range(1, 64));
  train_cmd->add_option("--resume", training.resume, "Results folder of an interrupted run: continue it exactly");
  train_cmd->add_option("--budget", training.budget, "Named budget of the experiment (default short)");
  train_cmd->add_option("--results", training.results, "Folder for new runs (default results)");
  train_cmd->add_option("--stop-after", training.stop_after, "Stop after this many new evaluations (CMA-ES) or training matches (online learners); resumable");

  coulomb::SweepOptions sweeping;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Train an experiment with several training seeds (and a grid of learner options), evaluate every learned team");
  sweep_cmd->add_option("experiment", sweeping.experiment, "Experiment file (configs/experiments/)")->required();
  sweep_cmd->add_option("--training-seeds", sweeping.training_seeds, "Trainings per setting, seed k moving the learner's and the training matches' seeds")
      ->check(CLI::Range(1, 1000));
  sweep_cmd->add_option("--set", sweeping.sets, "A grid axis: learner.OPTION=v1,v2,... (repeatable)");
  sweep_cmd->add_option("--budget", sweeping.budget, "Named budget of each training");
  sweep_cmd->add_option("--out", sweeping.out, "Sweep folder (default results/sweep-<experiment>); an existing one is continued");
  sweep_cmd->add_option("--matches", sweeping.matches, "Held-out evaluation matches per learned team and opponent (even)");
  sweep_cmd->add_option("--minutes", sweeping.minutes, "Length of each evaluation match")->check(kFinitePositive);
  sweep_cmd->add_option("--seed", sweeping.seed, "First held-out evaluation seed (above every training seed)")->check(kSeed);
  sweep_cmd->add_option("--jobs", sweeping.jobs, "Matches in parallel (processes)")->check(CLI::Range(1, 64));

  coulomb::CheckOptions check;
  CLI::App* check_cmd = app.add_subcommand("check", "Validate coulomb XML files: their schema, then coulomb's reader");
  check_cmd->add_option("files", check.files, "Team, tree, snapshot, scene, experiment, MDP or policy files")->required();
  check_cmd->add_option("--team", check.team, "Check trees against this team's names");
  check_cmd->add_option("--mdp", check.mdp, "Check policies against this MDP");

  coulomb::ExportOptions exporting;
  CLI::App* export_cmd = app.add_subcommand("export", "Bundle a trained team for the robots: team, tree, scene, provenance, MANIFEST.sha256");
  export_cmd->add_option("source", exporting.source, "A run folder (its params.xml) or a team file")->required();
  export_cmd->add_option("--out", exporting.out, "The bundle folder to create (must not exist)")->required();
  export_cmd->add_option("--scene", exporting.scene, "Scene the team plays in (default: the run's experiment's, else the MSL scene)");

  // The run registry: every train, evaluate and match --log records itself.
  std::string runs_experiment, runs_status, runs_kind, runs_registry;
  bool runs_json = false, runs_show_json = false;
  std::int64_t runs_show_id = 0;
  CLI::App* runs_cmd = app.add_subcommand("runs", "List the runs the registry holds ($COULOMB_REGISTRY, else results/registry.sqlite)");
  runs_cmd->add_option("--experiment", runs_experiment, "Only runs whose experiment (or teams) contain this text");
  runs_cmd->add_option("--status", runs_status, "Only runs with this status")
      ->check(CLI::IsMember({"running", "finished", "failed", "interrupted"}));
  runs_cmd->add_option("--kind", runs_kind, "Only runs of this kind")->check(CLI::IsMember({"train", "evaluate", "sweep", "match"}));
  runs_cmd->add_flag("--json", runs_json, "Print a JSON array");
  runs_cmd->add_option("--registry", runs_registry, "The registry file (default $COULOMB_REGISTRY, else results/registry.sqlite; "
                                                    "train records into its --results folder's)");
  CLI::App* runs_show_cmd = runs_cmd->add_subcommand("show", "Everything the registry holds about one run");
  runs_show_cmd->add_option("id", runs_show_id, "The run's id (coulomb runs lists them)")->required()->check(CLI::PositiveNumber);
  runs_show_cmd->add_flag("--json", runs_show_json, "Print it as JSON");

  coulomb::ReportOptions report;
  CLI::App* report_cmd = app.add_subcommand("report", "One self-contained HTML page of a training run: curve, evaluations, what it learned, replays");
  report_cmd->add_option("run", report.run_dir, "A run folder written by coulomb train")->required();
  report_cmd->add_option("--html", report.html, "The page to write")->required();

  coulomb::BenchMatchOptions bench;
  bench.scene = default_scene;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Benchmarks");
  CLI::App* bench_match_cmd = bench_cmd->add_subcommand("match", "Simulated seconds per wall second vs bare mj_step; --jobs");
  bench_cmd->require_subcommand(1);
  bench_match_cmd->add_option("--home", bench.home, "Home team file");
  bench_match_cmd->add_option("--away", bench.away, "Away team file");
  bench_match_cmd->add_option("--scene", bench.scene, "Scene file");
  bench_match_cmd->add_option("--minutes", bench.minutes, "Simulated minutes per match")->check(kFinitePositive);
  bench_match_cmd->add_option("--jobs", bench.jobs, "Independent matches in parallel")->check(CLI::Range(1, 64));
  bench_match_cmd->add_option("--seed", bench.seed, "Seed")->check(kSeed);
  bench_match_cmd->add_option("--repeats", bench.repeats, "Timings of each kind: the fastest of each, and the median ratio of each match to its replay timed beside it, are reported")
      ->check(CLI::Range(1, 100));

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line and exit 2, like every other bad input (CLI11's own codes are 100 and up).
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 2;
  }
  const std::string command_line = coulomb::joined_command_line(argc, argv);
  try {
    std::string output;
    if (*check_cmd) {
      // Every problem of every file, one line each; exit 2 if any file has one.
      return coulomb::check_files(check, std::cout, std::cerr) == 0 ? 0 : 2;
    }
    if (*explain_cmd) {
      output = coulomb::explain(explain);
    } else if (*tree_cmd) {
      const coulomb::TeamFile team = coulomb::load_team_file(tree_team);
      output = coulomb::tree_to_dot(*coulomb::load_tree(team.tree_path, team.theta));
    } else if (*scene_cmd) {
      // MuJoCo itself must accept the model before anything is written.
      const coulomb::SceneConfig scene = coulomb::load_scene_config(scene_path);
      coulomb::Simulation accepted(scene);
      coulomb::write_file_atomically(scene_out, coulomb::build_mjcf(scene));
      output = "wrote " + scene_out + "\n";
    } else if (*train_cmd) {
      // Bad input is refused before the run is recorded: it writes nothing, the registry included.
      const coulomb::ExperimentConfig experiment = coulomb::check_training_inputs(training);
      const coulomb::RunStart start{"train", training.experiment, file_sha256(training.experiment), coulomb::current_git_commit(),
                                    command_line, training_seeds(experiment, training.budget), training.resume};
      coulomb::RegisteredRun run(coulomb::registry_path(training.results), start, std::cerr);
      bool made_its_folder = false;
      training.on_folder = [&](const std::string& folder) {
        made_its_folder = true;
        run.folder(folder);
      };
      nlohmann::json headline;
      refused_input_leaves_no_row(
          run, [&] { output = coulomb::train(training, &headline); }, [&] { return !made_its_folder; });
      const std::string folder = headline.value("folder", std::string());
      if (headline.value("stopped", false)) run.interrupted(headline, folder);
      else run.finished(headline, folder);
    } else if (*sweep_cmd) {
      coulomb::check_sweep_inputs(sweeping);
      const coulomb::RunStart start{"sweep", sweeping.experiment, file_sha256(sweeping.experiment), coulomb::current_git_commit(),
                                    command_line, std::to_string(sweeping.training_seeds) + " training seeds", ""};
      coulomb::RegisteredRun run(coulomb::registry_path(), start, std::cerr);
      bool made_its_folder = false;
      sweeping.on_folder = [&](const std::string& folder) {
        made_its_folder = true;
        run.folder(folder);
      };
      nlohmann::json headline;
      refused_input_leaves_no_row(
          run, [&] { output = coulomb::sweep(sweeping, &headline); }, [&] { return !made_its_folder; });
      run.finished(headline, headline.value("folder", std::string()));
    } else if (*export_cmd) {
      output = coulomb::export_bundle(exporting);
    } else if (*evaluate_cmd) {
      coulomb::check_evaluation_inputs(evaluation);
      std::string teams = evaluation.candidate + " vs " + evaluation.baseline;
      if (!evaluation.league.empty()) {
        teams = "league:";
        for (const std::string& t : evaluation.league) teams += " " + t;
      }
      const coulomb::RunStart start{"evaluate", teams, "", coulomb::current_git_commit(), command_line,
                                    std::to_string(evaluation.seed) + ".." +
                                        std::to_string(evaluation.seed + static_cast<std::uint64_t>(evaluation.matches / 2) - 1),
                                    evaluation.csv};
      coulomb::RegisteredRun run(coulomb::registry_path(), start, std::cerr);
      nlohmann::json headline;
      // Its inputs were checked above; what it refuses later is a team's tree, still its input.
      refused_input_leaves_no_row(
          run, [&] { output = coulomb::evaluate(evaluation, &headline); }, [] { return true; });
      run.finished(headline);
    } else if (*mdp_solve_cmd) {
      output = coulomb::mdp_solve(mdp);
    } else if (*render_cmd) {
      if (render.out.empty() && render.frames_dir.empty()) throw std::invalid_argument("render needs --out FILE.mp4 or --frames DIR");
      output = coulomb::render_command(render);
    } else if (*thesis_cmd) {
      output = coulomb::thesis_command(thesis);
    } else if (*audit_cmd) {
      auditing.replays = !audit_no_replays;
      output = coulomb::audit_command(auditing);
    } else if (*stats_cmd) {
      output = coulomb::stats_command(stats);
    } else if (*replay_cmd) {
      coulomb::write_replay_html(replay_log, replay_out);
      output = "wrote " + replay_out + "\n";
    } else if (*bench_match_cmd) {
      output = coulomb::bench_match(bench);
    } else if (*report_cmd) {
      output = coulomb::report_command(report);
    } else if (*runs_cmd) {
      const std::optional<std::string> path = runs_registry.empty() ? coulomb::registry_path() : runs_registry;
      if (!path) throw std::invalid_argument("no registry: COULOMB_REGISTRY is off (give --registry FILE)");
      coulomb::RunRegistry registry(*path, coulomb::RunRegistry::Access::ReadExisting);
      if (*runs_show_cmd) {
        const auto run = registry.find(runs_show_id);
        if (!run) throw std::invalid_argument(*path + ": no run " + std::to_string(runs_show_id));
        output = runs_json || runs_show_json ? coulomb::runs_to_json({*run})[0].dump(2) + "\n" : coulomb::format_run(*run);
      } else {
        coulomb::RunFilter filter{runs_experiment, coulomb::run_status_from_name(runs_status), runs_kind};
        const auto runs = registry.list(filter);
        output = runs_json ? coulomb::runs_to_json(runs).dump(2) + "\n" : coulomb::format_runs(runs);
      }
    } else if (*serve_cmd) {
      // Bad files are refused before the run is recorded, as for a match.
      coulomb::match_config(serving.match);
      serving.checkpoints = !no_checkpoints;
      std::unique_ptr<coulomb::RegisteredRun> run;
      if (!serving.match.log.empty())
        run = std::make_unique<coulomb::RegisteredRun>(
            coulomb::registry_path(),
            coulomb::RunStart{"match", serving.match.home + " vs " + serving.match.away, "", coulomb::current_git_commit(),
                              command_line, std::to_string(serving.match.seed), serving.match.log},
            std::cerr);
      const coulomb::MatchResult result = coulomb::serve_match(serving, std::cout);
      if (run)
        run->finished({{"summary", "score " + std::to_string(result.teams[0].goals) + ":" + std::to_string(result.teams[1].goals)},
                       {"goals", {result.teams[0].goals, result.teams[1].goals}}, {"seconds", result.seconds}});
      output = coulomb::format_result(result);
      if (serving.match.quiet) output = output.substr(0, output.find('\n') + 1);
    } else if (*match_cmd) {
      // A logged match is a run worth finding again; a quick look at a score is not.
      // Built (its log opened) before it is recorded: an unwritable log is bad input.
      coulomb::Match game(coulomb::match_config(match));
      std::unique_ptr<coulomb::RegisteredRun> run;
      if (!match.log.empty())
        run = std::make_unique<coulomb::RegisteredRun>(
            coulomb::registry_path(),
            coulomb::RunStart{"match", match.home + " vs " + match.away, "", coulomb::current_git_commit(), command_line,
                              std::to_string(match.seed), match.log},
            std::cerr);
      const coulomb::MatchResult result = game.run();
      if (run)
        run->finished({{"summary", "score " + std::to_string(result.teams[0].goals) + ":" + std::to_string(result.teams[1].goals)},
                       {"goals", {result.teams[0].goals, result.teams[1].goals}}, {"seconds", result.seconds}});
      output = coulomb::format_result(result);
      if (match.quiet) output = output.substr(0, output.find('\n') + 1);
    }
    std::cout << output;
    return std::cout.good() ? 0 : 1;
  } catch (const coulomb::ConfigError& e) {
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "coulomb: error: " << e.what() << "\n";
    return 1;
  }
}
}  // namespace
