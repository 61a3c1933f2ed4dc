#include "robot_program.h"

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "coulomb/bundle/manifest.h"
#include "coulomb/core/errors.h"
#include "coulomb/gate/channel_registry.h"
#include "coulomb/params/team_file.h"
#include "coulomb/stack/agent_stack.h"
#include "coulomb/stack/drive_spec_file.h"
#include "coulomb/stack/robot_config.h"
#include "coulomb/stack/robot_driver.h"
#include "coulomb/stack/trace_wire.h"
#include "stop_signal.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;

AgentConfig agent_config(const RobotConfig& robot, const DriveSpec& drive) {
  AgentConfig c;
  c.drive = drive;
  c.player_number = static_cast<std::uint8_t>(robot.player_number);
  c.role = robot.player_number == 1 ? Role::Goalie : Role::Player;
  c.predict.cycle_period = robot.period;
  c.checkpoint_path = robot.checkpoint_path;
  c.supervisor.checkpoint_interval = robot.checkpoint_interval;
  c.tree_poll_cycles = 0;  // the robot runs the tree the bundle verified, never an edited one
  c.team_reports = true;  // what it sees, owns and does, to the coach and teammates robot.xml names
  c.localization = robot.localization;  // unset: the team file's
  c.world.localization.map.length = robot.field_length;
  c.world.localization.map.width = robot.field_width;
  return c;
}

}  // namespace

// Runs the stack on the wall clock until a stop signal or `o.seconds`, then stops it.
static int drive_until_stopped(const RobotProgramOptions& o, const RobotConfig& robot, AgentStack& stack,
                               std::ostream& out, std::ostream& err);
// Runs a cycle at each of the simulator's ticks, with the tick's stamp, and sends the cycle's
// trace to the simulator, until a stop signal or `o.seconds`.
static int step_in_lockstep(const RobotProgramOptions& o, const RobotConfig& robot, AgentStack& stack,
                            std::ostream& out);

int run_robot(const RobotProgramOptions& o, std::ostream& out, std::ostream& err) {
  const ChannelRegistry registry = ChannelRegistry::with_builtin_channels();
  std::unique_ptr<AgentStack> stack;
  RobotConfig robot;
  try {
    verify_bundle(o.bundle);
    const std::string robot_file = o.robot_file.empty() ? o.bundle + "/robot.xml" : o.robot_file;
    if (!std::filesystem::is_regular_file(robot_file))
      throw ConfigError(robot_file, 0, "no robot file: give --config ROBOT.xml (see configs/robots/loopback.xml)");
    robot = load_robot_config(robot_file, registry);
    // A file the robot writes inside its bundle would make the bundle fail its next check.
    if (!robot.checkpoint_path.empty()) {
      const fs::path bundle = fs::weakly_canonical(o.bundle), checkpoint = fs::weakly_canonical(robot.checkpoint_path);
      const auto [end, rest] = std::mismatch(bundle.begin(), bundle.end(), checkpoint.begin(), checkpoint.end());
      if (end == bundle.end())
        throw ConfigError(robot_file, 0, "the checkpoint " + robot.checkpoint_path + " lies inside the bundle: keep it outside");
    }
    if (o.player) {
      if (*o.player < 1 || *o.player > 5) throw std::invalid_argument("--player must be 1..5 (1 keeps goal)");
      robot.player_number = *o.player;
    }
    TeamFile team = load_team_file(o.bundle + "/" + kBundleTeam);
    if (robot.color) team.color = *robot.color;
    // The drive comes from the scene the team was trained in; a bundle without it is refused
    // rather than run on default motors.
    const std::string scene = o.bundle + "/scene.xml";
    if (!fs::is_regular_file(scene)) throw ConfigError(scene, 0, "the bundle has no scene.xml: the robot's drive comes from it");
    const DriveSpec drive = load_drive_spec(scene);
    stack = std::make_unique<AgentStack>(agent_config(robot, drive), team, make_gate(robot, registry));
  } catch (const std::exception& e) {  // ConfigError names its file and line
    err << "coulomb-robot: error: " << e.what() << "\n";
    return 2;
  }
  for (const Event& e : stack->events().events())
    if (e.kind == EventKind::CheckpointRestored) out << "coulomb-robot: " << e.detail << "\n";
  out << "coulomb-robot: player " << robot.player_number << " of team '" << stack->team().name << "', "
      << 1.0 / robot.period << " Hz" << std::endl;

  try {
    if (stack->stepped_by_clock()) {
      if (!robot.telemetry) {  // a clock channel a build registered without the lockstep option
        err << "coulomb-robot: error: " << robot.file << ": a lockstep robot needs <telemetry address=\"HOST:PORT\"/>\n";
        return 2;
      }
      return step_in_lockstep(o, robot, *stack, out);
    }
    return drive_until_stopped(o, robot, *stack, out, err);
  } catch (const std::exception& e) {  // a thread that cannot start, a checkpoint that cannot be taken
    err << "coulomb-robot: error: " << e.what() << "\n";
    return 1;
  }
}

static int step_in_lockstep(const RobotProgramOptions& o, const RobotConfig& robot, AgentStack& stack,
                            std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  UdpSocket telemetry = UdpSocket::bound({"0.0.0.0", 0});
  const auto started = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  std::size_t cycles = 0, escaped = 0;
  bool stepped = false;
  double last_hello = -1.0;
  RobotPorts announced;
  int signal = 0;
  // The ports the robot listens on, which its robot file may leave to the kernel (port 0).
  const auto ports = [&] {
    return RobotPorts{stack.listening_port("udp-devices").value_or(0), stack.listening_port("udp-intranet").value_or(0)};
  };
  while (signal == 0 && (o.seconds <= 0.0 || elapsed() < o.seconds)) {
    // Until the first tick the simulator does not know this robot is up, nor where it
    // listens: it says so ten times a second (a robot restarted mid-match too), and again
    // at once when a restarted gate moved a port.
    const RobotPorts now_listening = ports();
    if ((!stepped && (last_hello < 0.0 || elapsed() - last_hello >= 0.1)) || (stepped && !(now_listening == announced))) {
      const TraceDatagram hello = encode_hello(robot.player_number, Stamp{}, now_listening);
      telemetry.send_to(*robot.telemetry, hello.bytes.data(), hello.size);
      last_hello = elapsed();
      announced = now_listening;
    }
    if (const std::optional<Stamp> stamp = stack.wait_for_cycle(0.05)) {
      try {
        stack.cycle(*stamp);
      } catch (...) {
        ++escaped;  // as on the wall clock (RobotDriver): the robot keeps its control loop
      }
      // A port moved by a gate restart in this cycle is told before the trace: the simulator
      // reads both at once and sends the next cycle to the new port.
      if (!(ports() == announced)) {
        announced = ports();
        const TraceDatagram hello = encode_hello(robot.player_number, Stamp{}, announced);
        telemetry.send_to(*robot.telemetry, hello.bytes.data(), hello.size);
      }
      const TraceDatagram trace = encode_trace(stack.trace(), robot.player_number);
      telemetry.send_to(*robot.telemetry, trace.bytes.data(), trace.size);
      stepped = true;
      ++cycles;
    }
    signal = wait_for_stop_signal(0.0);
  }
  unblock_stop_signals();
  stack.stop_motors();
  stack.checkpoint_now();
  out << "coulomb-robot: stopped" << (signal != 0 ? (signal == SIGTERM ? " by SIGTERM" : " by SIGINT") : "") << " after "
      << cycles << " lockstep cycles" << (escaped > 0 ? ", " + std::to_string(escaped) + " escaped exceptions" : "")
      << "; checkpoint " << (robot.checkpoint_path.empty() ? "kept in memory" : robot.checkpoint_path) << std::endl;
  return 0;
}

static int drive_until_stopped(const RobotProgramOptions& o, const RobotConfig& robot, AgentStack& stack,
                               std::ostream& out, std::ostream& err) {
  RobotDriverConfig driver_config;
  driver_config.period = robot.period;
  driver_config.watchdog_timeout = robot.watchdog_timeout;
  // The watchdog runs beside a hung cycle, which owns the gate: it can only say so; the motor
  // driver's own timeout stops the wheels when commands stop arriving.
  // With a telemetry address (coulomb serve --realtime) the robot on its own clock says where
  // it listens (once a second, and at once when a gate restart moved a port) and, after each
  // cycle, what it decided: the simulator has no tick to learn either from.
  std::optional<UdpSocket> telemetry;
  if (robot.telemetry) telemetry = UdpSocket::bound({"0.0.0.0", 0});
  RobotPorts announced;
  std::size_t since_hello = 0;
  const auto hello_every = static_cast<std::size_t>(std::max(1.0, 1.0 / robot.period));
  RobotDriver::AfterCycle report;
  if (telemetry) {
    report = [&](const AgentStack& s) {
      const RobotPorts ports{s.listening_port("udp-devices").value_or(0), s.listening_port("udp-intranet").value_or(0)};
      if (since_hello == 0 || !(ports == announced)) {
        const TraceDatagram hello = encode_hello(robot.player_number, Stamp{}, ports);
        telemetry->send_to(*robot.telemetry, hello.bytes.data(), hello.size);
        announced = ports;
        since_hello = 0;
      }
      since_hello = (since_hello + 1) % hello_every;
      const TraceDatagram trace = encode_trace(s.trace(), robot.player_number);
      telemetry->send_to(*robot.telemetry, trace.bytes.data(), trace.size);
    };
  }
  RobotDriver driver(
      stack, driver_config, [&err](std::optional<LayerId>) { err << "coulomb-robot: a cycle overran its watchdog\n"; },
      report);
  driver.start();
  const auto started = std::chrono::steady_clock::now();
  int signal = 0;
  while (signal == 0) {
    double wait = 0.5;
    if (o.seconds > 0.0) {
      const double left = o.seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (left <= 0.0) break;
      wait = std::min(wait, left);
    }
    signal = wait_for_stop_signal(wait);
  }
  // A second stop signal ends the process at once, should the running cycle hang.
  unblock_stop_signals();
  driver.stop();  // the running cycle finishes; no new one starts
  stack.stop_motors();
  stack.checkpoint_now();
  out << "coulomb-robot: stopped" << (signal != 0 ? (signal == SIGTERM ? " by SIGTERM" : " by SIGINT") : "") << " after "
      << driver.cycles() << " cycles, " << driver.trips() << " watchdog trips"
      << (driver.escaped_exceptions() > 0 ? ", " + std::to_string(driver.escaped_exceptions()) + " escaped exceptions" : "")
      << "; checkpoint "
      << (robot.checkpoint_path.empty() ? "kept in memory" : robot.checkpoint_path) << std::endl;
  return 0;
}

}  // namespace coulomb
