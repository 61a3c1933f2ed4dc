#include "coulomb/env/parallel_matches.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

namespace coulomb {

MatchOutcome play_match(const MatchSpec& s, const SceneConfig& scene, double minutes, std::map<std::string, TeamFile>& teams) {
  auto team = [&](const std::string& path) -> const TeamFile& {
    auto it = teams.find(path);
    if (it == teams.end()) it = teams.emplace(path, load_team_file(path)).first;
    return it->second;
  };
  MatchConfig c;
  c.scene = scene;
  c.home = s.home_team != nullptr ? *s.home_team : team(s.home);
  c.away = s.away_team != nullptr ? *s.away_team : team(s.away);
  c.seed = s.seed;
  c.minutes = minutes;
  return outcome_of(Match(c).run());
}

MatchOutcome outcome_of(const MatchResult& r) {
  MatchOutcome o;
  o.home_goals = r.teams[0].goals;
  o.away_goals = r.teams[1].goals;
  for (std::size_t t = 0; t < 2; ++t) {
    const TeamPlayStats& p = r.play.teams[t];
    TeamMeasures& m = o.measures[t];
    m[static_cast<std::size_t>(OutcomeMeasure::Shots)] = p.shots;
    m[static_cast<std::size_t>(OutcomeMeasure::ShotsOnTarget)] = p.shots_on_target;
    m[static_cast<std::size_t>(OutcomeMeasure::PassesAttempted)] = p.passes_attempted;
    m[static_cast<std::size_t>(OutcomeMeasure::PassesCompleted)] = p.passes_completed;
    m[static_cast<std::size_t>(OutcomeMeasure::PossessionTenths)] = static_cast<int>(std::lround(10.0 * p.possession_seconds));
    int fouls = 0;
    for (const int f : p.fouls) fouls += f;
    m[static_cast<std::size_t>(OutcomeMeasure::Fouls)] = fouls;
    const TeamStats& stack = r.teams[t];
    TeamFaultCounts& f = o.faults[t];
    for (std::size_t k = 0; k < f.by_kind.size(); ++k) f.by_kind[k] = static_cast<int>(stack.faults_by_kind[k]);
    for (std::size_t k = 0; k < f.exceptions.size(); ++k) f.exceptions[k] = static_cast<int>(stack.exceptions_by_layer[k]);
    for (std::size_t k = 0; k < f.restarts.size(); ++k) f.restarts[k] = static_cast<int>(stack.restarts_by_layer[k]);
    f.stack_restarts = static_cast<int>(stack.escalations);
  }
  return o;
}

namespace {

// Every count of one team's faults in a fixed order: by kind, exceptions, restarts, stack restarts.
template <typename Visit>
void each_fault_number(TeamFaultCounts& f, Visit visit) {
  for (int& v : f.by_kind) visit(v);
  for (int& v : f.exceptions) visit(v);
  for (int& v : f.restarts) visit(v);
  visit(f.stack_restarts);
}

}  // namespace

std::array<std::int64_t, kOutcomeNumbers> outcome_numbers(const MatchOutcome& o) {
  std::array<std::int64_t, kOutcomeNumbers> n{};
  n[0] = o.home_goals;
  n[1] = o.away_goals;
  std::size_t at = 2;
  for (std::size_t t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < kOutcomeMeasureCount; ++k) n[at++] = o.measures[t][k];
  MatchOutcome copy = o;
  for (TeamFaultCounts& f : copy.faults) each_fault_number(f, [&](int& v) { n[at++] = v; });
  return n;
}

MatchOutcome outcome_from_numbers(const std::array<std::int64_t, kOutcomeNumbers>& n) {
  MatchOutcome o;
  o.home_goals = static_cast<int>(n[0]);
  o.away_goals = static_cast<int>(n[1]);
  std::size_t at = 2;
  for (std::size_t t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < kOutcomeMeasureCount; ++k) o.measures[t][k] = static_cast<int>(n[at++]);
  for (TeamFaultCounts& f : o.faults) each_fault_number(f, [&](int& v) { v = static_cast<int>(n[at++]); });
  return o;
}

namespace {

struct Record {
  std::int64_t index;
  std::array<std::int64_t, kOutcomeNumbers> outcome;
};
// Written with one write(): only a record of at most PIPE_BUF bytes arrives whole.
static_assert(sizeof(Record) <= PIPE_BUF, "a match record must fit one atomic pipe write");

}  // namespace

std::vector<MatchOutcome> play_matches(const std::vector<MatchSpec>& specs, const SceneConfig& scene, double minutes,
                                       int jobs) {
  std::vector<MatchOutcome> out(specs.size());
  std::map<std::string, TeamFile> teams;
  if (jobs <= 1) {
    for (std::size_t i = 0; i < specs.size(); ++i) out[i] = play_match(specs[i], scene, minutes, teams);
    return out;
  }
  struct Worker {
    pid_t pid;
    int fd;
  };
  std::vector<Worker> workers;
  for (int j = 0; j < jobs; ++j) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot fork a match worker");
    if (pid == 0) {
      close(fds[0]);
      int status = 0;
      try {
        for (std::size_t i = static_cast<std::size_t>(j); i < specs.size(); i += static_cast<std::size_t>(jobs)) {
          const MatchOutcome o = play_match(specs[i], scene, minutes, teams);
          const Record r{static_cast<std::int64_t>(i), outcome_numbers(o)};
          if (write(fds[1], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) {
            status = 3;
            break;
          }
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "coulomb: match worker: %s\n", e.what());
        status = 2;
      }
      close(fds[1]);
      _exit(status);
    }
    close(fds[1]);
    workers.push_back({pid, fds[0]});
  }
  // Every pipe is read as records arrive: a pipe holds about a hundred records, and a worker
  // whose pipe is full would wait for the others to finish.
  std::size_t received = 0;
  std::vector<pollfd> open_pipes;
  for (const Worker& w : workers) open_pipes.push_back({w.fd, POLLIN, 0});
  while (!open_pipes.empty()) {
    if (poll(open_pipes.data(), open_pipes.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < open_pipes.size();) {
      bool done = false;
      if (open_pipes[i].revents != 0) {
        Record r;
        const ssize_t n = read(open_pipes[i].fd, &r, sizeof r);  // a whole record or none (PIPE_BUF)
        if (n < 0 && errno == EINTR) {
          ++i;
          continue;
        }
        if (n == static_cast<ssize_t>(sizeof r) && r.index >= 0 && static_cast<std::size_t>(r.index) < out.size()) {
          out[static_cast<std::size_t>(r.index)] = outcome_from_numbers(r.outcome);
          ++received;
        } else {
          done = true;  // the worker's end closed (or wrote nonsense): its matches are counted below
        }
      }
      if (done) {
        close(open_pipes[i].fd);
        open_pipes.erase(open_pipes.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  }
  for (const pollfd& p : open_pipes) close(p.fd);
  bool failed = false;
  for (const Worker& w : workers) {
    int status = 0;
    pid_t done;
    while ((done = waitpid(w.pid, &status, 0)) < 0 && errno == EINTR) {
    }
    failed = failed || done != w.pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
  }
  if (failed || received != specs.size()) throw std::runtime_error("a match worker failed");
  return out;
}

}  // namespace coulomb
