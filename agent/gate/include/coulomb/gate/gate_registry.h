#pragma once
// Gates by name: a robot build, the simulator and tests pick their gate with one config
// line (`gate="scripted"`), never with code changes in other layers.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coulomb/gate/gate.h"

namespace coulomb {

class GateRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Gate>()>;

  // Holds the gates this build ships: "scripted" always.
  static GateRegistry with_builtin_gates();

  void add(const std::string& name, Factory factory);
  bool contains(const std::string& name) const { return factories_.count(name) != 0; }
  // Throws std::invalid_argument listing the known names when `name` is unknown.
  std::unique_ptr<Gate> create(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, Factory> factories_;
};

}  // namespace coulomb
