#include "mpi_matches.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "coulomb/params/team_file.h"

#ifdef COULOMB_HAS_MPI
#include <mpi.h>
#endif

namespace coulomb {
namespace {

MpiSession* g_session = nullptr;

}  // namespace

// What every other rank holds already: the scene goes once per run, not once per batch (CMA-ES
// sends a batch per candidate). Teams go with each batch and are dropped after it, so nothing
// grows with the number of candidates.
struct SentToRanks {
  std::string scene, scene_name;
};

#ifndef COULOMB_HAS_MPI

bool built_with_mpi() { return false; }
MpiSession::MpiSession(int&, char**&) : sent_(std::make_unique<SentToRanks>()) { g_session = this; }
MpiSession::~MpiSession() { g_session = nullptr; }
int MpiSession::serve() { return 0; }
void MpiSession::abort(const std::string& why) {
  std::fprintf(stderr, "coulomb: error: %s\n", why.c_str());
  std::exit(1);
}

std::vector<MatchOutcome> MpiSession::play_on_ranks(const std::vector<MatchSpec>& specs, const SceneConfig& scene,
                                                    double minutes) {
  return play_matches(specs, scene, minutes, 1);
}

#else

namespace {

enum Tag : int { kBatch = 1, kJob = 2, kResult = 3, kFailure = 4, kStop = 5 };
constexpr std::int64_t kBatchDone = -1;
// A batch is a scene, a few teams and the match list: far below this unless it is not ours.
constexpr int kMaxBatchBytes = 64 << 20;
// Below Open MPI's eager limits: a failing rank's report never waits for a receiver.
constexpr int kMaxFailureBytes = 1024;
// Open MPI's blocking receive spins a core while it waits; a rank that polls and sleeps leaves
// that core to the matches. The sleep grows while nothing comes, to a few milliseconds: nothing
// against a match of seconds, and the idle polling of rank 0 stays far below 1 % of a core.
constexpr auto kFirstPoll = std::chrono::microseconds(50);
constexpr auto kLongestPoll = std::chrono::milliseconds(4);

// The ranks no longer agree on what is in flight: end the whole job, as a killed rank does,
// rather than leave one waiting forever.
[[noreturn]] void abort_job(const std::string& why) {
  std::fprintf(stderr, "coulomb: error: mpi: %s\n", why.c_str());
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Waits, without spinning, for the next message from `source` (or any): its status.
MPI_Status wait_for_message(int source) {
  std::chrono::microseconds pause = kFirstPoll;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag != 0) return status;
    std::this_thread::sleep_for(pause);
    pause = std::min<std::chrono::microseconds>(2 * pause, kLongestPoll);
  }
}

int message_bytes(const MPI_Status& status) {
  int n = 0;
  MPI_Get_count(&status, MPI_BYTE, &n);
  return n;
}

std::string receive_text(const MPI_Status& status, int limit) {
  const int n = message_bytes(status);
  if (n < 0 || n > limit) throw std::runtime_error("mpi: a message from rank " + std::to_string(status.MPI_SOURCE) + " is too large");
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

// The batch as rank 0 sends it: the scene if the ranks do not hold it, every team of the
// batch once, and each match as (home id, away id, seed).
std::string batch_text(const std::vector<MatchSpec>& specs, const SceneConfig& scene, double minutes, const SentToRanks& sent) {
  if (scene.source.empty()) throw std::logic_error("mpi: a scene built in code cannot be sent to other ranks");
  nlohmann::json batch = {{"minutes", minutes}};
  if (scene.source != sent.scene || scene.source_name != sent.scene_name) {
    batch["scene"] = scene.source;
    batch["scene_name"] = scene.source_name;
  }
  nlohmann::json teams = nlohmann::json::array(), matches = nlohmann::json::array();
  std::map<std::string, int> by_path;
  std::map<const TeamFile*, int> by_address;
  auto team_id = [&](const std::string& path, const TeamFile* in_memory) {
    if (in_memory != nullptr) {
      if (const auto it = by_address.find(in_memory); it != by_address.end()) return it->second;
    } else if (const auto it = by_path.find(path); it != by_path.end()) {
      return it->second;
    }
    const TeamFile team = in_memory != nullptr ? *in_memory : load_team_file(path);
    // absolute(), not a normalised path: through a symlinked folder "a/link/.." is not "a".
    const std::string tree = std::filesystem::absolute(team.tree_path).string();
    const int id = static_cast<int>(teams.size());
    teams.push_back({{"id", id}, {"name", in_memory != nullptr ? team.name : path}, {"xml", team_file_to_xml(team, tree)}});
    if (in_memory != nullptr) by_address[in_memory] = id;
    else by_path[path] = id;
    return id;
  };
  for (const MatchSpec& s : specs) matches.push_back({team_id(s.home, s.home_team), team_id(s.away, s.away_team), s.seed});
  batch["teams"] = teams;
  batch["matches"] = matches;
  return batch.dump();
}

// A rank's copy of what rank 0 sent: the scene persists from batch to batch.
struct RankState {
  std::optional<SceneConfig> scene;
  std::map<int, TeamFile> teams;  // the current batch's
  double minutes{0.0};
  std::vector<MatchSpec> specs;  // the current batch; empty between batches
};

void read_batch(const std::string& text, RankState& state) {
  state.specs.clear();
  state.teams.clear();
  const nlohmann::json j = nlohmann::json::parse(text);
  if (j.contains("scene"))
    state.scene = parse_scene_config(j.at("scene").get<std::string>(), j.at("scene_name").get<std::string>());
  if (!state.scene) throw std::runtime_error("mpi: a batch without a scene");
  state.minutes = j.at("minutes").get<double>();
  for (const auto& t : j.at("teams"))
    state.teams[t.at("id").get<int>()] = parse_team_file(t.at("xml").get<std::string>(), t.at("name").get<std::string>(), "");
  for (const auto& m : j.at("matches")) {
    const auto home = state.teams.find(m.at(0).get<int>()), away = state.teams.find(m.at(1).get<int>());
    if (home == state.teams.end() || away == state.teams.end())
      throw std::runtime_error("mpi: a match names a team this rank was never sent");
    state.specs.push_back({"", "", m.at(2).get<std::uint64_t>(), &home->second, &away->second});
  }
}

}  // namespace

bool built_with_mpi() { return true; }

void MpiSession::abort(const std::string& why) { abort_job(why); }

MpiSession::MpiSession(int& argc, char**& argv) : sent_(std::make_unique<SentToRanks>()) {
  g_session = this;
  if (!launched_by_mpi()) return;
  // Funneled: rank 0 plays matches on a second thread that never calls MPI.
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("mpi: MPI_Init_thread failed");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_FUNNELED && size_ > 1)
    throw std::runtime_error("mpi: the MPI library does not allow a second thread (MPI_THREAD_FUNNELED)");
}

MpiSession::~MpiSession() {
  g_session = nullptr;
  if (!initialised_) return;
  if (rank_ == 0 && size_ > 1) {
    for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_BYTE, r, kStop, MPI_COMM_WORLD);
    if (cost_.matches + cost_.local_matches > 0) {
      const long all = cost_.matches + cost_.local_matches;
      std::fprintf(stderr,
                   "coulomb: mpi: %ld matches on %d ranks (%ld on rank 0's own thread); rank 0 coordinated for %.1f ms CPU, "
                   "%.1f us per match of it building batches and handling messages; sent %llu and received %llu bytes\n",
                   all, size_, cost_.local_matches, 1e3 * cost_.cpu_seconds,
                   1e6 * cost_.handling_cpu_seconds / static_cast<double>(all),
                   static_cast<unsigned long long>(cost_.bytes_sent), static_cast<unsigned long long>(cost_.bytes_received));
    }
  }
  MPI_Finalize();
}

int MpiSession::serve() {
  RankState state;
  std::string batch_error;
  for (;;) {
    const MPI_Status status = wait_for_message(0);
    switch (status.MPI_TAG) {
      case kStop:
        MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return 0;
      case kBatch: {
        std::string text;
        try {
          text = receive_text(status, kMaxBatchBytes);
        } catch (const std::exception& e) {
          abort_job("rank " + std::to_string(rank_) + ": " + e.what());  // the batch is still in flight
        }
        batch_error.clear();
        // A batch this rank cannot read fails each of its matches, back to rank 0.
        try {
          read_batch(text, state);
        } catch (const std::exception& e) {
          // Forget the scene too: a later batch that assumes this one's must fail, not play an older one.
          state.specs.clear();
          state.scene.reset();
          batch_error = e.what();
        }
        break;
      }
      case kJob: {
        std::int64_t index = 0;
        MPI_Recv(&index, 1, MPI_INT64_T, 0, kJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (index == kBatchDone) {
          state.specs.clear();
          batch_error.clear();
          break;
        }
        try {
          if (!batch_error.empty()) throw std::runtime_error(batch_error);
          if (index < 0 || static_cast<std::size_t>(index) >= state.specs.size())
            throw std::runtime_error("a match index outside the batch");
          std::map<std::string, TeamFile> no_files;
          const MatchOutcome o = play_match(state.specs[static_cast<std::size_t>(index)], *state.scene, state.minutes, no_files);
          std::array<std::int64_t, 1 + kOutcomeNumbers> result{};
          result[0] = index;
          const auto numbers = outcome_numbers(o);
          std::copy(numbers.begin(), numbers.end(), result.begin() + 1);
          MPI_Send(result.data(), static_cast<int>(result.size()), MPI_INT64_T, 0, kResult, MPI_COMM_WORLD);
        } catch (const std::exception& e) {
          std::string why = "rank " + std::to_string(rank_) + ", match " + std::to_string(index) + ": " + e.what();
          why.resize(std::min<std::size_t>(why.size(), kMaxFailureBytes));
          MPI_Send(why.data(), static_cast<int>(why.size()), MPI_BYTE, 0, kFailure, MPI_COMM_WORLD);
        }
        break;
      }
      default:
        abort_job("rank 0 sent a message of unknown kind " + std::to_string(status.MPI_TAG));
    }
  }
}

std::vector<MatchOutcome> MpiSession::play_on_ranks(const std::vector<MatchSpec>& specs, const SceneConfig& scene,
                                                    double minutes) {
  const double cpu_start = thread_cpu_seconds();
  double handling = 0.0;
  std::vector<MatchOutcome> out(specs.size());
  if (specs.empty()) return out;
  const std::string batch = batch_text(specs, scene, minutes, *sent_);
  if (batch.size() > static_cast<std::size_t>(kMaxBatchBytes)) throw std::runtime_error("mpi: the batch of matches is too large to send");
  for (int r = 1; r < size_; ++r) {
    MPI_Send(batch.data(), static_cast<int>(batch.size()), MPI_BYTE, r, kBatch, MPI_COMM_WORLD);
    cost_.bytes_sent += batch.size();
  }

  // The next match to hand out, shared with rank 0's own match thread.
  std::mutex mutex;
  std::size_t next = 0, local_done = 0;
  std::string local_failure;
  auto take = [&]() -> std::int64_t {
    std::lock_guard<std::mutex> lock(mutex);
    if (!local_failure.empty() || next >= specs.size()) return kBatchDone;
    return static_cast<std::int64_t>(next++);
  };
  auto send_job = [&](int rank, std::int64_t index) {
    MPI_Send(&index, 1, MPI_INT64_T, rank, kJob, MPI_COMM_WORLD);
    cost_.bytes_sent += sizeof index;
  };

  std::thread local([&] {
    std::map<std::string, TeamFile> teams;
    for (std::int64_t i = take(); i != kBatchDone; i = take()) {
      try {
        const MatchOutcome o = play_match(specs[static_cast<std::size_t>(i)], scene, minutes, teams);
        std::lock_guard<std::mutex> lock(mutex);
        out[static_cast<std::size_t>(i)] = o;
        ++local_done;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        local_failure = "rank 0, match " + std::to_string(i) + ": " + e.what();
      }
    }
  });
  // Whatever goes wrong below, rank 0's match thread is stopped and joined before it unwinds.
  struct JoinGuard {
    std::thread& thread;
    std::mutex& mutex;
    std::size_t& next;
    std::size_t end;
    ~JoinGuard() {
      {
        std::lock_guard<std::mutex> lock(mutex);
        next = end;
      }
      if (thread.joinable()) thread.join();
    }
  } guard{local, mutex, next, specs.size()};

  int busy = 0;
  for (int r = 1; r < size_; ++r) {
    const std::int64_t i = take();
    send_job(r, i);
    if (i != kBatchDone) ++busy;
  }
  handling += thread_cpu_seconds() - cpu_start;
  std::string failure;
  long remote_done = 0;
  while (busy > 0) {
    const MPI_Status status = wait_for_message(MPI_ANY_SOURCE);
    const double message_start = thread_cpu_seconds();
    if (status.MPI_TAG == kResult) {
      std::array<std::int64_t, 1 + kOutcomeNumbers> result{};
      MPI_Recv(result.data(), static_cast<int>(result.size()), MPI_INT64_T, status.MPI_SOURCE, kResult, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      cost_.bytes_received += sizeof result;
      if (result[0] < 0 || static_cast<std::size_t>(result[0]) >= out.size())
        abort_job("rank " + std::to_string(status.MPI_SOURCE) + " returned a match it was not given");
      {
        std::lock_guard<std::mutex> lock(mutex);
        std::array<std::int64_t, kOutcomeNumbers> numbers{};
        std::copy(result.begin() + 1, result.end(), numbers.begin());
        out[static_cast<std::size_t>(result[0])] = outcome_from_numbers(numbers);
      }
      ++remote_done;
    } else if (status.MPI_TAG == kFailure) {
      const std::string why = receive_text(status, kMaxFailureBytes);
      cost_.bytes_received += why.size();
      if (failure.empty()) failure = why;
      std::lock_guard<std::mutex> lock(mutex);
      next = specs.size();  // hand out nothing more: the batch has failed
    } else {
      abort_job("rank " + std::to_string(status.MPI_SOURCE) + " sent a message of unknown kind");
    }
    // The rank that answered is free: its next match, or the end of the batch.
    const std::int64_t i = take();
    send_job(status.MPI_SOURCE, i);
    if (i == kBatchDone) --busy;
    handling += thread_cpu_seconds() - message_start;
  }
  local.join();
  cost_.matches += remote_done;
  cost_.local_matches += static_cast<long>(local_done);
  cost_.cpu_seconds += thread_cpu_seconds() - cpu_start;
  cost_.handling_cpu_seconds += handling;
  if (failure.empty()) failure = local_failure;
  if (!failure.empty()) throw std::runtime_error("a match failed on " + failure);
  // Every rank read the batch (a rank that could not would have failed its matches): its
  // scene is held everywhere from now on.
  sent_->scene = scene.source;
  sent_->scene_name = scene.source_name;
  if (remote_done + static_cast<long>(local_done) != static_cast<long>(specs.size()))
    throw std::runtime_error("mpi: not every match came back");
  return out;
}

#endif  // COULOMB_HAS_MPI

bool running_on_mpi_ranks() { return g_session != nullptr && g_session->active(); }
bool mpi_initialised() { return g_session != nullptr && g_session->initialised(); }

std::vector<MatchOutcome> play_matches_anywhere(const std::vector<MatchSpec>& specs, const SceneConfig& scene,
                                                double minutes, int jobs) {
  if (g_session != nullptr && g_session->active() && g_session->coordinator())
    return g_session->play_on_ranks(specs, scene, minutes);
  return play_matches(specs, scene, minutes, jobs);
}

}  // namespace coulomb
