#include "coulomb/env/parallel_matches.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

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
  const MatchResult r = Match(c).run();
  return {r.teams[0].goals, r.teams[1].goals};
}

namespace {

struct Record {
  int index, home, away;
};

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
          const Record r{static_cast<int>(i), o.home_goals, o.away_goals};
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
  std::size_t received = 0;
  for (const Worker& w : workers) {
    Record r;
    for (;;) {
      // A record is tiny (12 bytes < PIPE_BUF): it arrives whole or not at all.
      const ssize_t n = read(w.fd, &r, sizeof r);
      if (n < 0 && errno == EINTR) continue;
      if (n != static_cast<ssize_t>(sizeof r)) break;
      if (r.index < 0 || static_cast<std::size_t>(r.index) >= out.size()) break;
      out[static_cast<std::size_t>(r.index)] = {r.home, r.away};
      ++received;
    }
    close(w.fd);
  }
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
