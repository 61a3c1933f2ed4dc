#pragma once
// In-memory channels for tests, snapshots and replays: an input that plays back prepared
// percept frames and an output that records every command.
#include <deque>
#include <memory>
#include <vector>

#include "coulomb/gate/gate.h"

namespace coulomb {

class ScriptedInput : public InputChannel {
 public:
  std::string name() const override { return "scripted"; }
  void open() override { ++opens_; }
  // Each read takes the next frame; with none left, the device delivers nothing (no fresh
  // frame), like a camera that stopped sending.
  void read(Stamp now, RawPercepts& into, FaultReports& faults) override;

  void push(const RawPercepts& frame) { frames_.push_back(frame); }
  // The next `count` reads throw, like a device whose driver lost its connection.
  void fail_next_reads(int count) { failures_ = count; }
  int opens() const { return opens_; }
  std::size_t pending() const { return frames_.size(); }

 private:
  std::deque<RawPercepts> frames_;
  int failures_{0};
  int opens_{0};
};

class RecordingOutput : public OutputChannel {
 public:
  std::string name() const override { return "recording"; }
  void write(const ActuatorCommand& command) override { written_.push_back(command); }
  const std::vector<ActuatorCommand>& written() const { return written_; }

 private:
  std::vector<ActuatorCommand> written_;
};

// A gate with one scripted input and one recording output; the raw pointers stay owned by
// the gate and valid for its lifetime.
struct ScriptedGate {
  std::unique_ptr<Gate> gate;
  ScriptedInput* input{nullptr};
  RecordingOutput* output{nullptr};
};
ScriptedGate make_scripted_gate();

}  // namespace coulomb
