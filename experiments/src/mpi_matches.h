#pragma once
// Open MPI as the scale-out engine. Under mpirun (or Slurm's srun) rank 0 runs the command as
// it would run alone and hands matches out as ranks become free (matches differ in length);
// every other rank only plays the matches it is handed and writes nothing. Without mpirun, or
// in a build without MPI (-DCOULOMB_MPI=OFF), nothing changes: `--jobs` forks processes.
//
// What crosses the wire: the scene file's text once per run; with each batch of matches, every
// team it plays as its team XML (θ in full precision; the tree by absolute path, so the ranks
// share a file system, as a cluster's nodes do) and (home, away, seed) per match; per match,
// its index out and (index, home goals, away goals) back.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coulomb/env/parallel_matches.h"

namespace coulomb {

// What rank 0 spent coordinating, for the README's projection to many ranks.
struct MpiCoordinatorCost {
  long matches{0};                  // played by the other ranks
  long local_matches{0};            // played by rank 0's own match thread
  double cpu_seconds{0.0};          // rank 0's coordinating thread, thread CPU time in all
  double handling_cpu_seconds{0.0}; // ... of it building batches and handling messages (not
                                    // the idle polling, which many ranks leave no time for)
  std::uint64_t bytes_sent{0}, bytes_received{0};
};

class MpiSession {
 public:
  // Initialises MPI only when the process was started by an MPI launcher (Open MPI's or a
  // PMI/PMIx environment such as srun's); otherwise the session is inactive.
  MpiSession(int& argc, char**& argv);
  // Rank 0 releases every other rank, prints its coordinating cost, and finalises MPI.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return size_ > 1; }
  bool initialised() const { return initialised_; }
  bool coordinator() const { return rank_ == 0; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ranks other than 0: play what rank 0 hands out until it says stop. The exit status.
  int serve();
  // Ends every rank of the job with `why` on stderr: for a rank that cannot go on while others
  // wait on it (MPI_Finalize would leave them waiting).
  [[noreturn]] void abort(const std::string& why);
  const MpiCoordinatorCost& cost() const { return cost_; }

 private:
  friend std::vector<MatchOutcome> play_matches_anywhere(const std::vector<MatchSpec>&, const SceneConfig&, double, int);
  std::vector<MatchOutcome> play_on_ranks(const std::vector<MatchSpec>& specs, const SceneConfig& scene, double minutes);

  bool initialised_{false};
  int rank_{0}, size_{1};
  MpiCoordinatorCost cost_;
  std::unique_ptr<struct SentToRanks> sent_;
};

// Every spec played, outcomes in the order of `specs`: over the MPI ranks when a session is
// active on rank 0, else with `jobs` processes on this machine.
std::vector<MatchOutcome> play_matches_anywhere(const std::vector<MatchSpec>& specs, const SceneConfig& scene,
                                                double minutes, int jobs);

// True under mpirun (or srun) with more than one rank.
bool running_on_mpi_ranks();
// True once MPI is initialised, even with a single rank: such a process must not fork.
bool mpi_initialised();

// True in a build with MPI (COULOMB_MPI).
bool built_with_mpi();

}  // namespace coulomb
