#include "coulomb/gate/gate.h"

#include <stdexcept>

#include "coulomb/gate/gate_registry.h"
#include "coulomb/gate/scripted_gate.h"

namespace coulomb {

void Gate::add_input(std::unique_ptr<InputChannel> channel) { inputs_.push_back(std::move(channel)); }
void Gate::add_output(std::unique_ptr<OutputChannel> channel) { outputs_.push_back(std::move(channel)); }

void Gate::open() {
  for (auto& c : inputs_) c->open();
  for (auto& c : outputs_) c->open();
}

void Gate::read(Stamp now, RawPercepts& into, FaultReports& faults) {
  into = kNoPercepts;
  into.stamp = now;
  for (auto& c : inputs_) c->read(now, into, faults);
}

bool Gate::has_cycle_clock() const {
  for (const auto& c : inputs_)
    if (c->is_cycle_clock()) return true;
  return false;
}

std::optional<std::uint16_t> Gate::listening_port(const std::string& channel) const {
  for (const auto& c : inputs_)
    if (c->name() == channel)
      if (const auto port = c->listening_port()) return port;
  return std::nullopt;
}

std::optional<Stamp> Gate::wait_for_cycle(double seconds) {
  for (auto& c : inputs_)
    if (c->is_cycle_clock()) return c->wait_for_cycle(seconds);
  return std::nullopt;
}

void Gate::write(const ActuatorCommand& command) {
  for (auto& c : outputs_) c->write(command);
}

std::vector<std::string> Gate::channel_names() const {
  std::vector<std::string> names;
  for (const auto& c : inputs_) names.push_back("in:" + c->name());
  for (const auto& c : outputs_) names.push_back("out:" + c->name());
  return names;
}

void ScriptedInput::read(Stamp now, RawPercepts& into, FaultReports&) {
  if (failures_ > 0) {
    --failures_;
    throw std::runtime_error("scripted input: device failure");
  }
  if (frames_.empty()) return;
  into = frames_.front();
  into.stamp = now;
  frames_.pop_front();
}

ScriptedGate make_scripted_gate() {
  ScriptedGate g;
  g.gate = std::make_unique<Gate>();
  auto input = std::make_unique<ScriptedInput>();
  auto output = std::make_unique<RecordingOutput>();
  g.input = input.get();
  g.output = output.get();
  g.gate->add_input(std::move(input));
  g.gate->add_output(std::move(output));
  return g;
}

GateRegistry GateRegistry::with_builtin_gates() {
  GateRegistry registry;
  registry.add("scripted", [] { return std::move(make_scripted_gate().gate); });
  return registry;
}

void GateRegistry::add(const std::string& name, Factory factory) { factories_[name] = std::move(factory); }

std::unique_ptr<Gate> GateRegistry::create(const std::string& name) const {
  const auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& [n, f] : factories_) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown gate '" + name + "' (known: " + known + ")");
  }
  return it->second();
}

std::vector<std::string> GateRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& [n, f] : factories_) names.push_back(n);
  return names;
}

}  // namespace coulomb
