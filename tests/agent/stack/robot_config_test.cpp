#include "coulomb/stack/robot_config.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/gate/device_wire.h"
#include "coulomb/gate/fixed_point_motors.h"
#include "coulomb/gate/udp_channels.h"

namespace coulomb {
namespace {

const ChannelRegistry& registry() {
  static const ChannelRegistry r = ChannelRegistry::with_builtin_channels();
  return r;
}

std::string robot_file(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<coulomb-robot format=\"1\">\n" + body + "</coulomb-robot>\n";
}

const std::string kChannels =
    "  <input channel=\"udp-devices\" listen=\"127.0.0.1:0\"/>\n"
    "  <output channel=\"udp-motors\" motors=\"127.0.0.1:5001\"/>\n";

TEST(RobotConfig, TheShippedLoopbackRobotLoads) {
  const RobotConfig c = load_robot_config(COULOMB_SOURCE_DIR "/configs/robots/loopback.xml", registry());
  EXPECT_EQ(c.player_number, 2);
  EXPECT_NEAR(c.period, 1.0 / 30.0, 1e-12);
  EXPECT_EQ(c.checkpoint_path, "");  // a bundle's template: no checkpoint inside the bundle
  ASSERT_EQ(c.inputs.size(), 1u);
  EXPECT_EQ(c.inputs[0].channel, "udp-devices");
  EXPECT_EQ(c.inputs[0].options.at("listen"), "127.0.0.1:5000");
  ASSERT_EQ(c.outputs.size(), 1u);
  const std::unique_ptr<Gate> gate = make_gate(c, registry());
  EXPECT_EQ(gate->channel_names(), (std::vector<std::string>{"in:udp-devices", "out:udp-motors"}));
}

TEST(RobotConfig, SwappingADeviceIsOneLine) {
  const RobotConfig c = parse_robot_config(
      robot_file("  <player number=\"1\"/>\n  <input channel=\"synthetic\"/>\n"
                 "  <output channel=\"udp-motors\" motors=\"127.0.0.1:5001\"/>\n"),
      "r.xml", registry());
  EXPECT_EQ(make_gate(c, registry())->channel_names(), (std::vector<std::string>{"in:synthetic", "out:udp-motors"}));
  EXPECT_EQ(c.checkpoint_path, "");  // none given: checkpoints stay in memory
}

TEST(RobotConfig, TheWorldModelIsTheTeamsUnlessTheRobotNamesOne) {
  const std::string player = "  <player number=\"2\"/>\n";
  EXPECT_FALSE(parse_robot_config(robot_file(player + kChannels), "r.xml", registry()).localization.has_value());
  const RobotConfig c = parse_robot_config(
      robot_file(player + "  <world-model localization=\"trilateration\" field_length=\"22\" field_width=\"14\"/>\n" + kChannels), "r.xml",
      registry());
  EXPECT_EQ(c.localization, Localization::Trilateration);
  EXPECT_EQ(c.field_length, 22.0);
  EXPECT_EQ(c.field_width, 14.0);
  try {
    parse_robot_config(robot_file(player + "  <world-model localization=\"gps\"/>\n" + kChannels), "r.xml", registry());
    ADD_FAILURE() << "an unknown world model was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("r.xml:4: localization 'gps' is none of"), std::string::npos) << e.what();
  }
}

// The thesis's motor-driver swap (ch. 6): another board with another wire protocol is one
// line of the robot file; the stack, its layers and every other channel are the same.
TEST(RobotConfig, TheMotorDriverIsSwappedByOneLineOfTheRobotFile) {
  UdpSocket board = UdpSocket::bound({"127.0.0.1", 0});
  const std::string port = std::to_string(board.local_port());
  ActuatorCommand command;
  command.wheel_speeds = {0.8, -1.25, 2.5};
  command.handler_on = true;
  std::vector<std::vector<std::uint8_t>> received;
  for (const char* driver : {"udp-motors", "udp-motors-fixed"}) {
    const RobotConfig c = parse_robot_config(
        robot_file("  <player number=\"1\"/>\n  <input channel=\"synthetic\"/>\n  <output channel=\"" + std::string(driver) +
                   "\" motors=\"127.0.0.1:" + port + "\"/>\n"),
        "r.xml", registry());
    const std::unique_ptr<Gate> gate = make_gate(c, registry());
    EXPECT_EQ(gate->channel_names(), (std::vector<std::string>{"in:synthetic", std::string("out:") + driver}));
    gate->open();
    gate->write(command);
    ASSERT_TRUE(board.wait_readable(2.0)) << driver;
    std::vector<std::uint8_t> bytes(kMaxDeviceDatagramBytes + 1);
    bool truncated = false;
    const std::optional<std::size_t> n = board.receive(bytes.data(), bytes.size(), truncated);
    ASSERT_TRUE(n);
    bytes.resize(*n);
    received.push_back(bytes);
  }
  // Each board reads its own protocol, and both read the same command.
  const std::optional<DecodedDevice> own = decode_device(received[0].data(), received[0].size());
  const std::optional<FixedMotorReading> fixed = decode_fixed_motor_frame(received[1].data(), received[1].size());
  ASSERT_TRUE(own);
  ASSERT_TRUE(fixed);
  EXPECT_FALSE(decode_device(received[1].data(), received[1].size()));
  const ActuatorCommand& sent = std::get<ActuatorCommand>(own->payload);
  for (std::size_t w = 0; w < kWheelCount; ++w) EXPECT_NEAR(fixed->wheel_speeds[w], sent.wheel_speeds[w], 0.0005);
  EXPECT_EQ(fixed->handler_on, sent.handler_on);
}

TEST(RobotConfig, TheIntranetKeyIsFoundBesideTheRobotFileAndMustBeTheOwnersOnly) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("coulomb-robot-key-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string key = (dir / "team.key").string();
  std::ofstream(key) << std::string(64, 'a') << "\n";
  ::chmod(key.c_str(), 0600);
  const std::string body =
      "  <player number=\"3\"/>\n" + kChannels +
      "  <input channel=\"udp-intranet\" listen=\"127.0.0.1:0\" key=\"team.key\"/>\n"
      "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:5100,127.0.0.1:5101\" key=\"team.key\"/>\n";
  const std::string file = (dir / "robot.xml").string();
  std::ofstream(file) << robot_file(body);
  const RobotConfig c = load_robot_config(file, registry());
  EXPECT_EQ(make_gate(c, registry())->channel_names(),
            (std::vector<std::string>{"in:udp-devices", "in:udp-intranet", "out:udp-motors", "out:udp-intranet"}));
  ::chmod(key.c_str(), 0644);  // readable by others: not a secret, refused
  EXPECT_THROW(load_robot_config(file, registry()), ConfigError);
  std::filesystem::remove_all(dir);
}

// Each defect is one ConfigError naming the file and the line it is on.
TEST(RobotConfig, ALockstepRobotIsSteppedByItsDevicesClockAndReportsToItsSimulator) {
  const RobotConfig c = parse_robot_config(
      robot_file("  <player number=\"3\" color=\"Cyan\"/>\n  <telemetry address=\"127.0.0.1:7000\"/>\n"
                 "  <input channel=\"udp-devices\" listen=\"127.0.0.1:0\" clock=\"lockstep\"/>\n"
                 "  <output channel=\"udp-motors\" motors=\"127.0.0.1:5001\"/>\n"),
      "robot.xml", registry());
  EXPECT_EQ(c.color, TeamColor::Cyan);
  ASSERT_TRUE(c.telemetry.has_value());
  EXPECT_EQ(c.telemetry->port, 7000);
  EXPECT_TRUE(make_gate(c, registry())->has_cycle_clock());
  const RobotConfig wall = parse_robot_config(robot_file("  <player number=\"3\"/>\n" + kChannels), "robot.xml", registry());
  EXPECT_FALSE(wall.color.has_value());  // the team file's colour
  EXPECT_FALSE(make_gate(wall, registry())->has_cycle_clock());
}

TEST(RobotConfig, EachDefectNamesTheFileAndLine) {
  struct Case {
    std::string body;
    int line;
    std::string says;
  };
  const std::vector<Case> cases{
      {"  <player number=\"6\"/>\n" + kChannels, 3, "player number must be 1..5"},
      {"  <player number=\"2\"/>\n  <input channel=\"camera9\"/>\n  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       4, "unknown input channel 'camera9'"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"robot:5000\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       4, "not an address:port: 'robot:5000'"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\" max_age=\"-1\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       4, "option 'max_age' = -1 is out of range"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\" lissen=\"x\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       4, "unknown option 'lissen'"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\"/>\n"
       "  <output channel=\"udp-motors\"/>\n",
       5, "option 'motors' is required"},
      {"  <player number=\"2\"/>\n  <cycle period=\"0.1\" watchdog=\"0.05\"/>\n" + kChannels, 4,
       "watchdog must be longer than the period"},
      {"  <player number=\"2\"/>\n  <checkpoint file=\"state/\"/>\n" + kChannels, 4, "checkpoint file must name a file"},
      {"  <player number=\"2\"/>\n  <player number=\"3\"/>\n" + kChannels, 4, "<player> given twice"},
      {"  <player number=\"2\"/>\n  <motor/>\n" + kChannels, 4, "unknown element <motor>"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\"/>\n", 2,
       "at least one <input> and one <output>"},
      {kChannels, 2, "<player number=\"N\"/> is required"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:0\"/>\n",
       5, "option 'motors' needs a port"},
      {"  <player number=\"2\"/>\n" + kChannels + "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:5100,\" key=\"/k\"/>\n",
       6, "not an address:port: ''"},
      {"  <player number=\"2\"/>\n" + kChannels + "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:5100\"/>\n", 6,
       "option 'key' is required"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\" max_datagrams_per_read=\"1.5\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       4, "must be whole"},
      {"  <player number=\"2\" color=\"Red\"/>\n" + kChannels, 3, "unknown team color 'Red'"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\" clock=\"lockstep\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       2, "a lockstep robot needs <telemetry"},
      {"  <player number=\"2\"/>\n  <input channel=\"udp-devices\" listen=\"127.0.0.1:1\" clock=\"simulated\"/>\n"
       "  <output channel=\"udp-motors\" motors=\"127.0.0.1:1\"/>\n",
       4, "option 'clock' must be wall or lockstep"},
      {"  <player number=\"2\"/>\n  <telemetry address=\"127.0.0.1:0\"/>\n" + kChannels, 4, "telemetry address needs a port"},
  };
  for (const Case& c : cases) {
    try {
      parse_robot_config(robot_file(c.body), "robot.xml", registry());
      ADD_FAILURE() << "accepted:\n" << c.body;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), "robot.xml");
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}


TEST(RobotConfig, ARobotOnItsOwnClockMayReportToATelemetryAddress) {
  // coulomb serve --realtime: the robot keeps its wall clock and tells the simulator its
  // ports and decisions.
  const RobotConfig c =
      parse_robot_config(robot_file("  <player number=\"2\"/>\n  <telemetry address=\"127.0.0.1:7000\"/>\n" + kChannels),
                         "robot.xml", registry());
  ASSERT_TRUE(c.telemetry.has_value());
  EXPECT_EQ(c.telemetry->port, 7000);
}

}  // namespace
}  // namespace coulomb
