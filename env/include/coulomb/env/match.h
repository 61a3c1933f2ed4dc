#pragma once
// A headless match: two teams of five agent stacks in the MuJoCo scene, the referee and a
// coach per team, stepped on the simulation clock. Same seed and configs give a byte-identical
// replay log.
#include <array>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "coulomb/coach/base_station.h"
#include "coulomb/env/match_stats.h"
#include "coulomb/env/play_frame.h"
#include "coulomb/env/referee.h"
#include "coulomb/env/remote_robots.h"
#include "coulomb/env/remote_stations.h"
#include "coulomb/env/robot_body.h"
#include "coulomb/env/sim_gate.h"
#include "coulomb/stack/agent_stack.h"

namespace coulomb {

enum class FaultType : std::uint8_t { CameraLoss, CorruptVision, MotorFault, LayerException, IntranetLoss, PowerFailure };

// One injected fault: `robot` -1 hits every robot; times in match seconds.
struct FaultWindow {
  FaultType type{FaultType::CameraLoss};
  int robot{-1};
  double from{0.0}, to{0.0};
  LayerId layer{LayerId::Decision};  // for LayerException: where the exception is thrown
};

// "camera-loss:m2:30-35", "exception:c1:Predict:20-21", "intranet-loss:all:0-60", ...
// "power-failure:m3:120-150": the robot's power is cut at 120 s (its whole stack is gone, its
// motors dead) and back at 150 s, when the stack is built again from its checkpoint on disk.
// Throws std::invalid_argument naming what is wrong.
FaultWindow parse_fault(const std::string& text);
// The window as parse_fault reads it back, exactly: "camera-loss:m2:31.25-34.5".
std::string fault_text(const FaultWindow& window);

struct MatchConfig {
  SceneConfig scene;
  TeamFile home;  // plays Magenta
  TeamFile away;  // plays Cyan
  std::uint64_t seed{1};
  double minutes{0.0};  // 0: two halves of the scene's half length
  std::string log_path;  // empty: no replay log
  std::vector<FaultWindow> faults;
  AgentConfig agent;
  // Robots in other processes (coulomb serve) instead of the match's own stacks; no layer
  // exception or corrupt frame can be injected into them (std::invalid_argument).
  RemoteRobots* remote{nullptr};
  // The two base stations in other processes instead of the match's own (coulomb serve).
  RemoteStations* stations{nullptr};
};

struct TeamStats {
  std::string name;
  int goals{0};
  double possession{0.0};  // seconds
  int kicks{0};
  int shots{0};  // kicks heading into the opponent goal mouth
  std::array<int, kSetPieceCount> set_pieces{};
  std::size_t faults{0};
  std::array<std::size_t, kFaultKindCount> faults_by_kind{};   // what was wrong
  std::array<std::size_t, kChannelCount> faults_by_channel{};  // where it came in
  std::array<std::size_t, kLayerCount> exceptions_by_layer{};  // exceptions caught by the supervisor (in-process stacks)
  std::array<std::size_t, kLayerCount> restarts_by_layer{};
  std::size_t restarts{0};
  std::size_t escalations{0};
  std::size_t lost_commands{0};  // remote robots: cycles with no answer by the deadline
  std::size_t lost_station_cycles{0};  // a remote base station: cycles with no answer by the deadline
  std::size_t power_failures{0};       // stacks destroyed by a power cut
  std::size_t checkpoint_restores{0};  // stacks that resumed from their checkpoint on disk at power-on
};

struct MatchResult {
  std::array<TeamStats, 2> teams;
  double seconds{0.0};
  std::int64_t cycles{0};
  int dropped_balls{0};
  MatchStatistics play;  // what `coulomb stats` computes from this match's log
  bool remote{false};    // robots in other processes: their restarts are in their own logs, not here
};

// How a branch of a match differs from the match it came from (Match::branch).
struct BranchOptions {
  // Reseeds the branch's sensor, intranet and kicker generators: the same state played on with
  // other noise. Unset: the branch continues exactly as the match would.
  std::optional<std::uint64_t> noise_seed;
  std::string log_path;  // the branch's own replay log (from the branching cycle on); empty: none
};

class Match {
 public:
  explicit Match(MatchConfig config);
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  // The whole match state copied between cycles: MuJoCo's data, every agent stack, both base
  // stations and their intranet queues, the referee, the statistics and every generator.
  // Without a noise seed the branch and this match step to the same states byte for byte.
  // Matches with remote robots are not branched (std::logic_error).
  std::unique_ptr<Match> branch(const BranchOptions& options = {}) const;

  // One agent cycle (and the physics steps under it); false once the game has ended.
  bool step();
  MatchResult run();
  MatchResult result() const;

  const Simulation& simulation() const { return sim_; }
  void record_physics(PhysicsScript* script) { sim_.record(script); }
  Simulation& simulation() { return sim_; }
  const AgentStack& agent(int robot) const { return *stacks_[static_cast<std::size_t>(robot)]; }
  // Online learners adjust θ and decisions between cycles.
  AgentStack& agent(int robot) { return *stacks_[static_cast<std::size_t>(robot)]; }
  const SimInput& input(int robot) const { return *inputs_[static_cast<std::size_t>(robot)]; }
  const Referee& referee() const { return referee_; }
  // The last cycle as the replay log records it.
  const PlayFrame& frame() const { return frame_; }
  int holder() const { return holder_; }
  // The team whose handler held the ball last (-1 before anyone did): possession as the
  // primary reinforcement counts it, kept while the ball runs free.
  int last_holder_team() const { return last_holder_team_; }
  const RobotBody& body(int robot) const { return bodies_[static_cast<std::size_t>(robot)]; }
  // Without power (a power-failure window): the robot has no agent stack (agent() must not be called).
  bool robot_down(int robot) const { return stacks_[static_cast<std::size_t>(robot)] == nullptr; }
  std::int64_t cycles() const { return cycles_; }
  double length() const { return match_seconds_; }  // s on the clock: both halves
  // The match clock at the start of the last cycle: what its faults were judged by.
  double cycle_time() const { return cycle_time_; }
  // Commits the replay log as it stands, for a match (a branch) stopped before its end; the
  // match logs nothing more. A match dropped unfinished without it leaves no log.
  void end_log();
  const MatchConfig& config() const { return config_; }

 private:
  Match(const Match& origin, const BranchOptions& options);
  void open_log();
  bool fault_active(FaultType type, int robot, double t) const;
  void sense(int robot, double t);
  void act(double dt);
  void take_remote_cycle(int robot);
  void speak_to_players(int team, const std::vector<RawDatagram>& sent, double t);
  // Remote stations: what they sent in a cycle reaches no robot in that cycle (the intranet's
  // latency), so their cycle runs while the robots' does.
  bool stations_beside_robots() const;
  void finish_stations(double t);
  void switch_power(double t);
  std::unique_ptr<AgentStack> make_stack(int robot);
  void retire(int robot);
  void update_handlers();
  int possessor() const;
  void record_frame(const RefereeCommands& issued, const RefereeCalls& calls);
  void write_log_header();
  void write_log_cycle();

  MatchConfig config_;
  double match_seconds_;
  Simulation sim_;
  Referee referee_;
  // The power-failure checkpoints' folder, the match's own: removed after the stacks that write
  // into it are gone (declared before them), also when the constructor throws.
  struct OwnedFolder {
    std::string path;
    OwnedFolder() = default;
    OwnedFolder(const OwnedFolder&) = delete;
    OwnedFolder& operator=(const OwnedFolder&) = delete;
    ~OwnedFolder();
  };
  OwnedFolder power_dir_;
  std::array<std::unique_ptr<BaseStation>, 2> stations_;  // fed by its players' reports and the referee
  std::array<SimIntranetInput*, 2> station_in_{};
  std::array<SimIntranetOutput*, 2> station_out_{};
  std::vector<RobotBody> bodies_;
  std::vector<SimInput*> inputs_;
  std::vector<SimOutput*> outputs_;
  std::vector<std::unique_ptr<AgentStack>> stacks_;  // remote robots: their teams' trees and θ only
  std::array<const CycleTrace*, kRobots> traces_{};  // each robot's last cycle, as the log records it
  std::array<RemoteCycle, kRobots> remote_{};
  std::array<std::vector<RawDatagram>, 2> station_reports_;  // remote stations: delivered this cycle
  std::array<StationCycle, 2> station_cycles_;
  std::array<CycleTrace, kRobots> remote_traces_{};
  std::array<std::size_t, 2> remote_faults_{};
  std::array<std::array<std::size_t, kFaultKindCount>, 2> remote_faults_by_kind_{};
  std::array<std::array<std::size_t, kChannelCount>, 2> remote_faults_by_channel_{};
  std::array<std::size_t, kRobots> lost_commands_{};
  std::uint16_t cycle_lost_{0};  // bit r: robot r's command lost this cycle
  std::uint8_t cycle_stations_lost_{0};  // bit t: team t's remote station lost this cycle
  std::array<std::size_t, 2> lost_station_cycles_{};
  // What the stacks a power cut destroyed counted (faults, restarts, ...), per team.
  std::array<TeamStats, 2> retired_{};
  CycleTrace dead_trace_;  // what a robot without power did this cycle: nothing
  std::vector<std::mt19937_64> sensor_rng_;
  std::mt19937_64 intranet_rng_;
  std::mt19937_64 kicker_rng_;
  struct Pending {
    double deliver_at;
    int robot;
    RawDatagram datagram;
  };
  std::deque<Pending> intranet_;  // coach -> player
  std::deque<Pending> reports_;   // player -> its coach (`robot` is the sender)
  std::vector<std::uint16_t> exception_fired_;  // per exception window: the robots it has hit (bit r)
  int last_touch_team_{-1};
  int holder_{-1};
  int last_holder_team_{-1};
  int cycle_touch_{-1};   // robot that touched the ball last in this cycle's physics steps
  int cycle_kicker_{-1};  // robot whose kick left in this cycle
  PlayFrame frame_;
  StatsAccumulator stats_;
  std::int64_t cycles_{0};
  double cycle_time_{0.0};
  std::array<double, 2> possession_{};
  std::array<int, 2> kicks_{}, shots_{};
  std::string log_file_;  // where the log ends up (a symlink followed)
  std::string log_tmp_;   // written here first, renamed at the end; empty: written through
  std::ofstream log_;
  std::string line_;
};

}  // namespace coulomb
