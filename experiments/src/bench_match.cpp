#include "bench_match.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <vector>

#include "coulomb/env/match.h"

namespace coulomb {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU seconds of the calling thread: what the work cost, without the time the machine gave to
// others (on this shared 2-core machine wall times of one match drifted by 20-40 % between runs).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

MatchConfig config(const BenchMatchOptions& o, std::uint64_t seed) {
  MatchConfig c;
  c.scene = load_scene_config(o.scene);
  c.home = load_team_file(o.home);
  c.away = load_team_file(o.away);
  c.seed = seed;
  c.minutes = o.minutes;
  return c;
}

// Wall seconds for one full match.
double time_match(const MatchConfig& c, PhysicsScript* script = nullptr) {
  Match m(c);
  m.record_physics(script);
  const double start = thread_cpu_seconds();
  m.run();
  return thread_cpu_seconds() - start;
}

// Wall seconds of bare mj_step over `steps`, on a fresh model; replaying `script` if given.
double time_physics(const SceneConfig& scene, long steps, const PhysicsScript* script) {
  Simulation bare(scene);
  const double start = thread_cpu_seconds();
  if (script != nullptr) {
    bare.replay(*script, steps);
  } else {
    for (long i = 0; i < steps; ++i) bare.step();
  }
  return thread_cpu_seconds() - start;
}

}  // namespace

std::string bench_match(const BenchMatchOptions& o) {
  const MatchConfig base = config(o, o.seed);
  const double simulated = o.minutes * 60.0;

  // 1. The match: ten agent stacks, sensing, referee, coaches and physics. The physics
  // script is recorded in a separate, untimed run (recording copies state every held step).
  PhysicsScript script;
  time_match(base, &script);
  const long steps = static_cast<long>(simulated / base.scene.physics.timestep + 0.5);

  // 2. Bare physics on the same generated model, timestep and contacts, mj_step alone: with
  // the match's own controls and hand-set states replayed (the same motion and contacts),
  // and standing still, as mujoco-testspeed runs a model.
  double match_cpu = 1e300, replay_cpu = 1e300, still_cpu = 1e300, slowest_match = 0.0;
  // Each match is timed back to back with its replay: the host's speed drifts by a third
  // within minutes here, so a ratio within a pair is steadier than one of two minima taken
  // minutes apart.
  std::vector<double> paired;
  for (int r = 0; r < std::max(1, o.repeats); ++r) {
    const double m = time_match(base);
    match_cpu = std::min(match_cpu, m);
    slowest_match = std::max(slowest_match, m);
    const double replay = time_physics(base.scene, steps, &script);
    replay_cpu = std::min(replay_cpu, replay);
    paired.push_back(replay / m);
    still_cpu = std::min(still_cpu, time_physics(base.scene, steps, nullptr));
  }
  std::sort(paired.begin(), paired.end());
  const std::size_t half = paired.size() / 2;
  const double paired_median = paired.size() % 2 == 1 ? paired[half] : 0.5 * (paired[half - 1] + paired[half]);

  char buf[1024];
  std::string out;
  const double match_rate = simulated / match_cpu, replay_rate = simulated / replay_cpu,
               still_rate = simulated / still_cpu;
  std::snprintf(buf, sizeof buf,
                "5v5 match            %.0f simulated s in %6.2f CPU s: %6.1f simulated s per CPU s\n"
                "bare mj_step, replay %.0f simulated s in %6.2f CPU s: %6.1f  (the match's motion and contacts)\n"
                "bare mj_step, still  %.0f simulated s in %6.2f CPU s: %6.1f  (robots and ball at rest)\n"
                "ratio to the replayed bare physics %.3f (budget >= 0.85); to the still scene %.3f\n"
                "fastest of %d timings each; the slowest match took %.2f CPU s (thread CPU time: the machine's other load left out)\n"
                "paired (each match and its replay back to back): median ratio %.3f, from %.3f to %.3f over %zu pairs\n",
                simulated, match_cpu, match_rate, simulated, replay_cpu, replay_rate, simulated, still_cpu, still_rate,
                match_rate / replay_rate, match_rate / still_rate, std::max(1, o.repeats), slowest_match, paired_median,
                paired.front(), paired.back(), paired.size());
  out += buf;

  // 3. Independent matches in parallel: matches per hour with `jobs` threads vs one.
  if (o.jobs > 1) {
    const double one = time_match(config(o, o.seed + 1));
    // One process per job, as independent matches run in practice: in one process two
    // threads measured only 1.3x here, two processes 1.97x.
    const auto parallel_start = Clock::now();
    std::vector<pid_t> children;
    for (int j = 0; j < o.jobs; ++j) {
      const pid_t pid = fork();
      if (pid == 0) {
        time_match(config(o, o.seed + 1 + static_cast<std::uint64_t>(j)));
        _exit(0);
      }
      if (pid < 0) throw std::runtime_error("bench: cannot fork a job");
      children.push_back(pid);
    }
    for (pid_t pid : children) {
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("bench: a parallel match failed");
    }
    const double parallel_wall = seconds_since(parallel_start);
    const double serial_per_hour = 3600.0 / one, parallel_per_hour = 3600.0 * o.jobs / parallel_wall;
    std::snprintf(buf, sizeof buf,
                  "%d jobs: %.0f matches/hour vs %.0f with one job: %.2fx (budget >= 1.8x on 2 cores; %u cores here)\n",
                  o.jobs, parallel_per_hour, serial_per_hour, parallel_per_hour / serial_per_hour,
                  std::thread::hardware_concurrency());
    out += buf;
  }
  return out;
}

}  // namespace coulomb
