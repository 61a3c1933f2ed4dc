#include "coulomb/gate/device_wire.h"

#include "coulomb/core/byte_codec.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

constexpr std::array<std::uint8_t, 4> kMagic{'C', 'L', 'D', 'V'};
constexpr std::size_t kLengthOffset = 20;
constexpr std::size_t kEncoderPayload = 3 * 8 + 2;
constexpr std::size_t kActuatorPayload = 3 * 8 + 1 + 8 + 8 + 1;

ByteWriter header(DeviceDatagram& d, DeviceKind kind, std::uint32_t sequence, Stamp stamp) {
  ByteWriter w(d.bytes.data(), d.bytes.size());
  for (std::uint8_t b : kMagic) w.u8(b);
  w.u16(kDeviceWireVersion);
  w.u8(static_cast<std::uint8_t>(kind));
  w.u8(0);
  w.u32(sequence);
  w.i64(stamp.micros);
  w.u16(0);  // the payload length, patched once written
  return w;
}

DeviceDatagram finish(DeviceDatagram& d, ByteWriter& w) {
  w.patch_u16(kLengthOffset, static_cast<std::uint16_t>(w.size() - kDeviceHeaderBytes));
  d.size = static_cast<std::uint16_t>(w.size());
  return d;
}

}  // namespace

DeviceDatagram encode_device(const VisionFrame& frame, std::uint32_t sequence, Stamp stamp) {
  DeviceDatagram d;
  ByteWriter w = header(d, DeviceKind::Vision, sequence, stamp);
  w.u16(static_cast<std::uint16_t>(frame.objects.size()));
  for (const VisionObject& o : frame.objects) {
    w.i16(static_cast<std::int16_t>(o.id));
    w.f64(o.distance);
    w.f64(o.angle);
  }
  return finish(d, w);
}

DeviceDatagram encode_device(const EncoderFrame& frame, std::uint32_t sequence, Stamp stamp) {
  DeviceDatagram d;
  ByteWriter w = header(d, DeviceKind::Encoders, sequence, stamp);
  for (double s : frame.wheel_speeds) w.f64(s);
  w.u8(frame.ball_in_handler ? 1 : 0);
  w.u8(frame.kicker_ready ? 1 : 0);
  return finish(d, w);
}

DeviceDatagram encode_device(const ActuatorCommand& command, std::uint32_t sequence, Stamp stamp) {
  DeviceDatagram d;
  ByteWriter w = header(d, DeviceKind::Actuators, sequence, stamp);
  for (double s : command.wheel_speeds) w.f64(s);
  w.u8(command.kick ? 1 : 0);
  w.f64(command.kick_power);
  w.f64(command.kick_elevation_deg);
  w.u8(command.handler_on ? 1 : 0);
  return finish(d, w);
}

DeviceDatagram encode_device(CycleTick, std::uint32_t sequence, Stamp stamp) {
  DeviceDatagram d;
  ByteWriter w = header(d, DeviceKind::CycleTick, sequence, stamp);
  return finish(d, w);
}

std::optional<DecodedDevice> decode_device(const std::uint8_t* data, std::size_t size, const char** error) {
  auto refuse = [&](const char* why) -> std::optional<DecodedDevice> {
    if (error != nullptr) *error = why;
    return std::nullopt;
  };
  if (data == nullptr || size < kDeviceHeaderBytes) return refuse("shorter than the header");
  if (size > kMaxDeviceDatagramBytes) return refuse("longer than any device datagram");
  ByteReader r(data, 0, size);
  for (std::uint8_t b : kMagic)
    if (r.u8() != b) return refuse("bad magic");
  if (r.u16() != kDeviceWireVersion) return refuse("device wire version mismatch");
  const std::uint8_t kind = r.u8();
  if (r.u8() != 0) return refuse("reserved byte not zero");
  DecodedDevice out;
  out.sequence = r.u32();
  out.stamp = Stamp{r.i64()};
  if (out.stamp.micros < 0 || out.stamp.micros > kMaxWireStamp) return refuse("stamp out of range");
  if (r.u16() != size - kDeviceHeaderBytes) return refuse("payload length does not match the datagram");
  switch (kind) {
    case static_cast<std::uint8_t>(DeviceKind::Vision): {
      out.kind = DeviceKind::Vision;
      const std::uint16_t count = r.u16();
      if (count > kMaxVisionObjects) return refuse("more vision objects than a frame holds");
      if (r.remaining() != count * kVisionObjectBytes) return refuse("vision payload length does not match its count");
      VisionFrame frame;
      for (std::uint16_t i = 0; i < count; ++i) {
        const std::int16_t id = r.i16();
        if (!is_vision_id(id)) return refuse("unknown vision object id");
        VisionObject o;
        o.id = static_cast<VisionId>(id);
        o.distance = r.in_range(0.0, kMaxWireDistance);
        o.angle = r.in_range(-kMaxWireAngle, kMaxWireAngle);
        frame.objects.push_back(o);
      }
      out.payload = frame;
      break;
    }
    case static_cast<std::uint8_t>(DeviceKind::Encoders): {
      out.kind = DeviceKind::Encoders;
      if (r.remaining() != kEncoderPayload) return refuse("encoder payload length");
      EncoderFrame frame;
      for (double& s : frame.wheel_speeds) s = r.in_range(-kMaxWireWheelSpeed, kMaxWireWheelSpeed);
      frame.ball_in_handler = r.boolean();
      frame.kicker_ready = r.boolean();
      out.payload = frame;
      break;
    }
    case static_cast<std::uint8_t>(DeviceKind::Actuators): {
      out.kind = DeviceKind::Actuators;
      if (r.remaining() != kActuatorPayload) return refuse("actuator payload length");
      ActuatorCommand command;
      command.stamp = out.stamp;
      for (double& s : command.wheel_speeds) s = r.in_range(-kMaxWireWheelSpeed, kMaxWireWheelSpeed);
      command.kick = r.boolean();
      command.kick_power = r.in_range(0.0, 1.0);
      command.kick_elevation_deg = r.in_range(0.0, 90.0);
      command.handler_on = r.boolean();
      out.payload = command;
      break;
    }
    case static_cast<std::uint8_t>(DeviceKind::CycleTick):
      out.kind = DeviceKind::CycleTick;
      if (r.remaining() != 0) return refuse("a cycle tick has no payload");
      out.payload = CycleTick{};
      break;
    default:
      return refuse("unknown device datagram kind");
  }
  if (!r.ok()) return refuse("a value out of range, not finite, or not a flag");
  if (!r.at_end()) return refuse("bytes after the payload");
  return out;
}

SequenceGuard::Verdict SequenceGuard::check(std::uint32_t sequence) {
  if (!started_) {
    started_ = true;
    last_ = sequence;
    behind_in_a_row_ = 0;
    return Verdict::Accepted;
  }
  if (sequence == last_) return Verdict::Duplicate;
  // Serial-number order: newer when the forward distance is under half the number space.
  if (static_cast<std::uint32_t>(sequence - last_) < 0x80000000u) {
    last_ = sequence;
    behind_in_a_row_ = 0;
    return Verdict::Accepted;
  }
  if (++behind_in_a_row_ >= kResyncAfter) {
    last_ = sequence;
    behind_in_a_row_ = 0;
    return Verdict::Accepted;
  }
  return Verdict::OutOfOrder;
}

}  // namespace coulomb
