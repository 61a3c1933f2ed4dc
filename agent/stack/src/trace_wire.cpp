#include "coulomb/stack/trace_wire.h"

#include <cmath>
#include <cstring>

#include "coulomb/core/byte_codec.h"

namespace coulomb {
namespace {

constexpr std::uint8_t kMagic[4] = {'C', 'L', 'T', 'R'};
constexpr std::size_t kHeaderBytes = 16;

// As the replay log writes them (replay_log.cpp): a value that is not a number is 0, and the
// datagram still decodes.
double finite(double v) { return std::isfinite(v) ? v : 0.0; }

void vec(ByteWriter& w, const Vec2& v) {
  w.f64(finite(v.x()));
  w.f64(finite(v.y()));
}

Vec2 vec(ByteReader& r) {
  const double x = r.f64();
  return {x, r.f64()};
}

ByteWriter header(TraceDatagram& d, TraceKind kind, int player, Stamp stamp) {
  ByteWriter w(d.bytes.data(), d.bytes.size());
  for (std::uint8_t m : kMagic) w.u8(m);
  w.u16(kTraceWireVersion);
  w.u8(static_cast<std::uint8_t>(kind));
  w.u8(static_cast<std::uint8_t>(player));
  w.i64(stamp.micros);
  return w;
}

}  // namespace

TraceDatagram encode_trace(const CycleTrace& t, int player) {
  TraceDatagram d;
  ByteWriter w = header(d, TraceKind::Trace, player, t.stamp);
  w.i16(static_cast<std::int16_t>(t.decision.strategy));
  w.i16(static_cast<std::int16_t>(t.decision.local));
  w.u8(static_cast<std::uint8_t>(t.decision.atomic));
  w.u8(static_cast<std::uint8_t>(t.psi.reason));
  w.u8(t.actuators.kick ? 1 : 0);
  std::uint8_t up = 0;
  for (int l = 0; l < kLayerCount; ++l)
    if (t.layer_ok[static_cast<std::size_t>(l)]) up = static_cast<std::uint8_t>(up | (1u << l));
  w.u8(up);
  vec(w, t.fields[static_cast<int>(VectorType::Move)].vector);
  vec(w, t.fields[static_cast<int>(VectorType::Kick)].vector);
  vec(w, t.motion.decision_vector);
  w.f64(finite(t.motion.speed));
  w.u8(static_cast<std::uint8_t>(t.faults.size()));
  for (const FaultReport& f : t.faults) {
    w.u8(static_cast<std::uint8_t>(f.kind));
    w.u8(static_cast<std::uint8_t>(f.channel));
  }
  w.u8(static_cast<std::uint8_t>(t.decision.path.size()));
  for (std::int16_t node : t.decision.path) w.i16(node);
  d.size = static_cast<std::uint16_t>(w.size());
  return d;
}

TraceDatagram encode_hello(int player, Stamp stamp, RobotPorts ports) {
  TraceDatagram d;
  ByteWriter w = header(d, TraceKind::Hello, player, stamp);
  w.u16(ports.devices);
  w.u16(ports.intranet);
  d.size = static_cast<std::uint16_t>(w.size());
  return d;
}

std::optional<DecodedTrace> decode_trace(const std::uint8_t* data, std::size_t size, const char** error) {
  auto refuse = [&](const char* why) -> std::optional<DecodedTrace> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (size < kHeaderBytes || size > kMaxTraceBytes) return refuse("wrong length");
  if (std::memcmp(data, kMagic, sizeof kMagic) != 0) return refuse("not a trace datagram");
  ByteReader r(data, 4, size);
  if (r.u16() != kTraceWireVersion) return refuse("unknown version");
  DecodedTrace d;
  const std::uint8_t kind = r.u8();
  if (kind != static_cast<std::uint8_t>(TraceKind::Trace) && kind != static_cast<std::uint8_t>(TraceKind::Hello))
    return refuse("unknown kind");
  d.kind = static_cast<TraceKind>(kind);
  d.player = r.u8();
  if (d.player < 1 || d.player > 5) return refuse("player out of range");
  d.stamp = Stamp{r.i64()};
  if (d.stamp.micros < 0) return refuse("negative stamp");
  CycleTrace& t = d.trace;
  t.stamp = d.stamp;
  if (d.kind == TraceKind::Hello) {
    d.ports.devices = r.u16();
    d.ports.intranet = r.u16();
    if (!r.ok() || !r.at_end()) return refuse("wrong length");
    if (d.ports.devices == 0) return refuse("no devices port");  // the intranet's may be 0: none
    return d;
  }
  t.decision.strategy = r.i16();
  t.decision.local = r.i16();
  const std::uint8_t atomic = r.u8(), reason = r.u8(), kick = r.u8(), up = r.u8();
  if (atomic >= static_cast<std::uint8_t>(AtomicDecision::Count) || reason >= static_cast<std::uint8_t>(PsiReason::Count) ||
      kick > 1 || up >= (1u << kLayerCount))
    return refuse("value out of range");
  t.decision.atomic = static_cast<AtomicDecision>(atomic);
  t.psi.reason = static_cast<PsiReason>(reason);
  t.actuators.kick = kick == 1;
  for (int l = 0; l < kLayerCount; ++l) t.layer_ok[static_cast<std::size_t>(l)] = ((up >> l) & 1u) != 0;
  t.fields[static_cast<int>(VectorType::Move)].vector = vec(r);
  t.fields[static_cast<int>(VectorType::Kick)].vector = vec(r);
  t.motion.decision_vector = vec(r);
  t.motion.speed = r.f64();
  const std::uint8_t faults = r.u8();
  if (faults > t.faults.capacity()) return refuse("too many faults");
  for (int i = 0; i < faults; ++i) {
    FaultReport f;
    const std::uint8_t k = r.u8(), c = r.u8();
    if (k >= static_cast<std::uint8_t>(FaultKind::Count) || c >= static_cast<std::uint8_t>(Channel::Count))
      return refuse("fault out of range");
    f.kind = static_cast<FaultKind>(k);
    f.channel = static_cast<Channel>(c);
    f.stamp = d.stamp;
    t.faults.push_back(f);
  }
  const std::uint8_t nodes = r.u8();
  if (nodes > t.decision.path.capacity()) return refuse("path too long");
  for (int i = 0; i < nodes; ++i) t.decision.path.push_back(r.i16());
  if (!r.ok()) return refuse("a number not finite, or the datagram too short");
  if (!r.at_end()) return refuse("bytes after the trace");
  return d;
}

}  // namespace coulomb
