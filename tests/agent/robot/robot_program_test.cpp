// coulomb-robot as a robot runs it: a process started on a bundle, its motors on a UDP port
// of the test, stopped by SIGTERM and started again.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/stat.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../gate/scripted_box.h"
#include "coulomb/bundle/manifest.h"
#include "coulomb/gate/device_wire.h"
#include "coulomb/gate/intranet_seal.h"
#include "coulomb/gate/udp_channels.h"
#include "coulomb/supervisor/checkpoint.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The baseline team as `coulomb export` lays it out, with its manifest.
std::string make_bundle(const std::string& root) {
  const std::string dir = root + "/bundle";
  fs::create_directories(dir);
  std::string team = slurp(COULOMB_SOURCE_DIR "/configs/teams/baseline.xml");
  const std::string shipped_tree = "<tree file=\"../trees/baseline.xml\"/>";
  team.replace(team.find(shipped_tree), shipped_tree.size(), "<tree file=\"tree.xml\"/>");
  spit(dir + "/team.xml", team);
  spit(dir + "/tree.xml", slurp(COULOMB_SOURCE_DIR "/configs/trees/baseline.xml"));
  spit(dir + "/scene.xml", slurp(COULOMB_SOURCE_DIR "/configs/scenes/msl.xml"));
  write_manifest(dir, {"team.xml", "tree.xml", "scene.xml"});
  return dir;
}

// `more`: further channel lines.
std::string make_robot_file(const std::string& root, std::uint16_t motors_port, const std::string& more = "") {
  const std::string path = root + "/robot.xml";
  spit(path, "<?xml version=\"1.0\"?>\n<coulomb-robot format=\"1\">\n  <player number=\"3\"/>\n"
             "  <checkpoint file=\"player3.checkpoint\" interval=\"0.2\"/>\n  <input channel=\"synthetic\"/>\n"
             "  <output channel=\"udp-motors\" motors=\"127.0.0.1:" +
                 std::to_string(motors_port) + "\"/>\n" + more + "</coulomb-robot>\n");
  return path;
}

struct Process {
  pid_t pid{-1};
  std::string out, err;  // files holding its stdout and stderr
};

Process start(const std::vector<std::string>& args, const std::string& root, const std::string& tag) {
  Process p;
  p.out = root + "/" + tag + ".out";
  p.err = root + "/" + tag + ".err";
  std::vector<char*> argv;  // built before the fork: the child only calls async-signal-safe functions
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  p.pid = fork();
  if (p.pid == 0) {
    const int o = open(p.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(p.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return p;
}

// The exit status, or -1 if it did not exit within `seconds` (then it is killed).
// `meanwhile` runs while it waits and once after the exit (a reader that keeps a socket drained).
int wait_exit(const Process& p, double seconds, const std::function<void()>& meanwhile = {}) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (meanwhile) meanwhile();
    if (waitpid(p.pid, &status, WNOHANG) == p.pid) {
      if (meanwhile) meanwhile();
      return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(p.pid, SIGKILL);
  waitpid(p.pid, &status, 0);
  return -1;
}

// Motor datagrams that arrive within `seconds`; the last one in `last`.
int motor_datagrams(UdpSocket& motors, int wanted, double seconds, ActuatorCommand* last = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::array<std::uint8_t, kMaxDeviceDatagramBytes> buffer{};
  int got = 0;
  while (got < wanted && std::chrono::steady_clock::now() < deadline) {
    bool truncated = false;
    if (const auto n = motors.receive(buffer.data(), buffer.size(), truncated)) {
      const auto d = decode_device(buffer.data(), *n);
      if (d && d->kind == DeviceKind::Actuators) {
        ++got;
        if (last != nullptr) *last = std::get<ActuatorCommand>(d->payload);
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  return got;
}

// Each test's files in a folder of its own, removed however the test ends.
class CoulombRobot : public ::testing::Test {
 protected:
  void SetUp() override {
    root = ::testing::TempDir() + "/coulomb-robot-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  std::string root;
};

TEST_F(CoulombRobot, RunsABundleStopsOnSigtermWithACheckpointAndResumesFromIt) {
  const std::string bundle = make_bundle(root);
  UdpSocket motors = UdpSocket::bound({"127.0.0.1", 0});
  const std::string robot = make_robot_file(root, motors.local_port());
  const std::string program = COULOMB_ROBOT_PROGRAM;

  const Process first = start({program, "--bundle", bundle, "--config", robot}, root, "first");
  EXPECT_EQ(motor_datagrams(motors, 10, 20.0), 10) << slurp(first.err);  // it drives at 30 Hz
  kill(first.pid, SIGTERM);
  EXPECT_EQ(wait_exit(first, 10.0), 0) << slurp(first.err);
  // Its last command stands the robot still.
  ActuatorCommand last;
  last.wheel_speeds = {1.0, 1.0, 1.0};
  motor_datagrams(motors, 1000, 0.2, &last);
  EXPECT_EQ(last.wheel_speeds, (std::array<double, kWheelCount>{0.0, 0.0, 0.0}));
  EXPECT_FALSE(last.kick);
  EXPECT_FALSE(last.handler_on);
  const std::string said = slurp(first.out);
  EXPECT_NE(said.find("player 3 of team 'baseline'"), std::string::npos) << said;
  EXPECT_NE(said.find("stopped by SIGTERM"), std::string::npos) << said;
  EXPECT_TRUE(fs::is_regular_file(root + "/player3.checkpoint"));

  const Process second = start({program, "--bundle", bundle, "--config", robot, "--seconds", "0.2"}, root, "second");
  EXPECT_EQ(wait_exit(second, 20.0), 0) << slurp(second.err);
  EXPECT_NE(slurp(second.out).find("resumed from " + root + "/player3.checkpoint"), std::string::npos)
      << slurp(second.out);
}

TEST_F(CoulombRobot, RefusesACheckpointInsideItsBundle) {
  const std::string bundle = make_bundle(root);
  const std::string robot = root + "/robot.xml";
  spit(robot, "<?xml version=\"1.0\"?>\n<coulomb-robot format=\"1\">\n  <player number=\"3\"/>\n"
              "  <checkpoint file=\"bundle/p.checkpoint\"/>\n  <input channel=\"synthetic\"/>\n"
              "  <output channel=\"udp-motors\" motors=\"127.0.0.1:9\"/>\n</coulomb-robot>\n");
  const Process p = start({COULOMB_ROBOT_PROGRAM, "--bundle", bundle, "--config", robot, "--seconds", "5"}, root, "inside");
  EXPECT_EQ(wait_exit(p, 20.0), 2);
  EXPECT_NE(slurp(p.err).find("lies inside the bundle"), std::string::npos) << slurp(p.err);
  EXPECT_FALSE(fs::exists(bundle + "/p.checkpoint"));
}

TEST_F(CoulombRobot, RefusesABundleWithOneChangedByteAndRunsNothing) {
  const std::string bundle = make_bundle(root);
  std::string tree = slurp(bundle + "/tree.xml");
  tree[tree.size() / 2] = tree[tree.size() / 2] == 'a' ? 'b' : 'a';
  spit(bundle + "/tree.xml", tree);
  const std::string robot = make_robot_file(root, 9);
  const Process p = start({COULOMB_ROBOT_PROGRAM, "--bundle", bundle, "--config", robot, "--seconds", "5"}, root, "bad");
  EXPECT_EQ(wait_exit(p, 20.0), 2);
  const std::string err = slurp(p.err);
  EXPECT_NE(err.find("coulomb-robot: error: "), std::string::npos) << err;
  EXPECT_NE(err.find("tree.xml"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(root + "/player3.checkpoint"));
}

TEST_F(CoulombRobot, ReportsToItsTeamOverTheIntranetSealedWithTheTeamKey) {
  const std::string bundle = make_bundle(root);
  const std::string key = root + "/team.key";
  spit(key, "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef\n");
  ::chmod(key.c_str(), 0600);
  UdpSocket base_station = UdpSocket::bound({"127.0.0.1", 0});
  const std::string robot = make_robot_file(
      root, 9,
      "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:" + std::to_string(base_station.local_port()) +
          "\" key=\"team.key\"/>\n");
  IntranetOpener opener(IntranetKey::load(key));
  std::array<int, 8> by_type{};
  std::array<std::uint8_t, kMaxIntranetPacketBytes + 1> buffer{};
  int opened = 0, refused = 0, undecoded = 0, misnamed = 0, packets = 0;
  // Read as the robot sends: a socket left to fill for the whole run could drop some.
  auto drain = [&] {
    bool truncated = false;
    while (const auto n = base_station.receive(buffer.data(), buffer.size(), truncated)) {
      ++packets;
      if (truncated) {
        ++refused;
        continue;
      }
      opener.open_packet(buffer.data(), *n, [&](SealVerdict v, const RawDatagram& d, int sender) {
        if (v != SealVerdict::Accepted) {
          ++refused;
          return;
        }
        const auto decoded = decode_datagram(d);
        if (!decoded || !std::holds_alternative<PlayerDatagram>(decoded->value)) {
          ++undecoded;
          return;
        }
        const auto& player = std::get<PlayerDatagram>(decoded->value);
        if (sender != 3 || player.player_number != 3) ++misnamed;
        ++opened;
        ++by_type[player.payload.index()];
      });
    }
  };
  const Process p = start({COULOMB_ROBOT_PROGRAM, "--bundle", bundle, "--config", robot, "--seconds", "1.5"}, root, "reports");
  EXPECT_EQ(wait_exit(p, 20.0, drain), 0) << slurp(p.err);
  EXPECT_EQ(refused, 0);
  EXPECT_EQ(undecoded, 0);
  EXPECT_EQ(misnamed, 0);
  // About 45 cycles at 30 Hz: World, BallOwning and DecisionVector each, Report once a second.
  EXPECT_GE(by_type[0], 15);                // PlayerWorldData (a loaded machine runs fewer cycles)
  EXPECT_EQ(by_type[1], by_type[0]);        // BallOwningData
  EXPECT_EQ(by_type[2], by_type[0]);        // DecisionVectorData
  EXPECT_GE(by_type[3], 1);                 // ReportData
  EXPECT_LE(by_type[3], 2);
  EXPECT_EQ(opened, by_type[0] * 3 + by_type[3]);
  EXPECT_EQ(packets, by_type[0]);  // a cycle's reports in one packet
}

// A port free now (the socket that found it is closed again) for a process's config file.
std::uint16_t free_udp_port() { return UdpSocket::bound({"127.0.0.1", 0}).local_port(); }

std::string box_command(const std::string& command, const std::string& team = "") {
  return "{\"command\":\"" + command + "\",\"targetTeam\":\"" + team + "\"}" + std::string(1, '\0');
}

TEST_F(CoulombRobot, TheBaseStationRelaysTheRefereeBoxToARobotThatReportsToIt) {
  // The referee box -> the base station (coulomb-robot --coach) -> the team intranet -> the
  // robot's Transfer layer, whose game state its checkpoint records.
  const std::string bundle = make_bundle(root);
  const std::string key = root + "/team.key";
  spit(key, "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef\n");
  ::chmod(key.c_str(), 0600);
  ScriptedBox box;
  const std::uint16_t station_port = free_udp_port(), robot_port = free_udp_port();
  const std::string robot = make_robot_file(
      root, 9,
      "  <input channel=\"udp-intranet\" listen=\"127.0.0.1:" + std::to_string(robot_port) + "\" key=\"team.key\"/>\n" +
          "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:" + std::to_string(station_port) + "\" key=\"team.key\"/>\n");
  const std::string coach = root + "/coach.xml";
  spit(coach, "<?xml version=\"1.0\"?>\n<coulomb-coach format=\"1\">\n  <team name=\"coulomb\" address=\"224.16.32.74\"/>\n"
              "  <refbox address=\"127.0.0.1:" + std::to_string(box.port()) + "\"/>\n"
              "  <input channel=\"udp-intranet\" listen=\"127.0.0.1:" + std::to_string(station_port) + "\" key=\"team.key\"/>\n"
              "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:" + std::to_string(robot_port) + "\" key=\"team.key\"/>\n"
              "</coulomb-coach>\n");
  const Process station = start({COULOMB_ROBOT_PROGRAM, "--bundle", bundle, "--coach", "--config", coach, "--seconds", "6"},
                                root, "station");
  const Process player = start({COULOMB_ROBOT_PROGRAM, "--bundle", bundle, "--config", robot, "--seconds", "6"}, root, "player");
  bool connected = false;
  for (int k = 0; k < 20 && !connected; ++k) connected = box.accept_station();
  ASSERT_TRUE(connected) << slurp(station.err);
  // The box hears the team's worldstate; once it places player 3, the robot runs and reports.
  bool placed = false;
  for (int k = 0; k < 100 && !placed; ++k) {
    const std::string worldstate = box.read_message();
    EXPECT_NE(worldstate.find("\"type\":\"worldstate\""), std::string::npos) << worldstate;
    placed = worldstate.find("\"id\":3") != std::string::npos;
  }
  EXPECT_TRUE(placed) << slurp(player.err);
  box.write(box_command("STOP") + box_command("KICKOFF", "224.16.32.74") + box_command("START"));
  EXPECT_EQ(wait_exit(station, 20.0), 0) << slurp(station.err);
  EXPECT_EQ(wait_exit(player, 20.0), 0) << slurp(player.err);

  const std::string said = slurp(station.out);
  EXPECT_NE(said.find("base station of team 'baseline'"), std::string::npos) << said;
  EXPECT_NE(said.find(" 0 refused, 3 referee commands relayed"), std::string::npos) << said;
  EXPECT_EQ(said.find(" 0 reports taken"), std::string::npos) << said;
  const std::optional<AgentCheckpoint> saved = CheckpointStore(root + "/player3.checkpoint").load();
  ASSERT_TRUE(saved.has_value());
  EXPECT_EQ(saved->game.relayed_serial, 3);
  EXPECT_EQ(saved->game.last_command, RefereeCommand::Start);
  EXPECT_EQ(saved->game.set_piece, SetPiece::KickOff);
  EXPECT_EQ(saved->game.side, SetPieceSide::Ours);  // the box named the team's own address
}

TEST_F(CoulombRobot, TheBaseStationRefusesABaseStationFileWithoutItsKey) {
  const std::string bundle = make_bundle(root);
  const std::string coach = root + "/coach.xml";
  spit(coach, slurp(COULOMB_SOURCE_DIR "/configs/robots/base-station.xml"));
  const Process p = start({COULOMB_ROBOT_PROGRAM, "--bundle", bundle, "--coach", "--config", coach, "--seconds", "5"}, root, "nokey");
  EXPECT_EQ(wait_exit(p, 20.0), 2);
  const std::string err = slurp(p.err);
  EXPECT_NE(err.find("coach.xml:"), std::string::npos) << err;
  EXPECT_NE(err.find("/etc/coulomb/team.key"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace coulomb
