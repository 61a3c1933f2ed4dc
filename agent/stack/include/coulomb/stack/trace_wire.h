#pragma once
// A robot's decision trace on the wire: what the replay log records of each cycle (strategy,
// local, atomic decision, ψ's reason, the field vectors, the tree path, the faults and the
// layers that were down), sent by a lockstep robot to `coulomb serve` after each cycle, so the
// networked match logs what the robots decided. Format version kTraceWireVersion,
// little-endian, documented in configs/README.md ("Trace datagrams"):
//   [0..3] "CLTR"  [4..5] version  [6] kind (1 trace, 2 hello)  [7] player  [8..15] stamp (µs)
//   hello: the ports the robot's devices and intranet inputs listen on (u16 each)
//   trace: strategy i16, local i16, atomic u8, psi reason u8, kick u8, layers up (bit l) u8,
//          F_move, F_kick, F_T (2 f64 each), speed f64, faults n u8 + n × (kind u8, channel u8),
//          path n u8 + n × i16
// decode_trace refuses anything short, long, non-finite or out of range whole.
#include <array>
#include <cstdint>
#include <optional>

#include "coulomb/stack/agent_stack.h"

namespace coulomb {

constexpr std::uint16_t kTraceWireVersion = 1;
constexpr std::size_t kMaxTraceBytes = 16 + 8 + 7 * 8 + 1 + 48 * 2 + 1 + 48 * 2;

enum class TraceKind : std::uint8_t { Trace = 1, Hello = 2 };

struct TraceDatagram {
  std::array<std::uint8_t, kMaxTraceBytes> bytes{};
  std::uint16_t size{0};
};

TraceDatagram encode_trace(const CycleTrace& trace, int player);
// A lockstep robot's "I am up, and listen here": sent until its first cycle comes, and again
// whenever a restarted gate moved a port.
struct RobotPorts {
  std::uint16_t devices{0}, intranet{0};
  bool operator==(const RobotPorts& o) const { return devices == o.devices && intranet == o.intranet; }
};
TraceDatagram encode_hello(int player, Stamp stamp, RobotPorts ports);

struct DecodedTrace {
  TraceKind kind{TraceKind::Trace};
  int player{0};
  Stamp stamp{};
  CycleTrace trace;  // only what the wire carries; the rest stays default
  RobotPorts ports;  // a hello's
};

std::optional<DecodedTrace> decode_trace(const std::uint8_t* data, std::size_t size, const char** error = nullptr);

}  // namespace coulomb
