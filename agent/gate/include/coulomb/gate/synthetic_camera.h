#pragma once
// A camera without a field: every read renders the same 23-object MSL scene with the ball
// circling the robot and the opponents drifting, plus the given datagrams (e.g. the coach's
// strategy). For benchmarks, allocation checks and smoke-testing a robot build on the bench.
// Fills the frame in place, allocating nothing.
#include "coulomb/gate/gate.h"

namespace coulomb {

class SyntheticCamera : public InputChannel {
 public:
  explicit SyntheticCamera(BoundedVector<RawDatagram, 4> datagrams = {}) : datagrams_(datagrams) {}
  std::string name() const override { return "synthetic"; }
  void open() override { first_ = true; }
  void read(Stamp now, RawPercepts& into, FaultReports& faults) override;

 private:
  BoundedVector<RawDatagram, 4> datagrams_;
  bool first_{true};
};

}  // namespace coulomb
