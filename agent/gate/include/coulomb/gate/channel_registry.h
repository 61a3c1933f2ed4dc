#pragma once
// Channels by name (thesis §5.1: swapping a device is swapping one channel): robot.xml names
// each of its robot's devices (`<input channel="udp-devices" listen="0.0.0.0:5000"/>`) and the
// registry builds it from the element's options. A robot build adds its own drivers here.
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "coulomb/gate/gate.h"

namespace coulomb {

// A channel's options as robot.xml gives them. Each accessor throws std::invalid_argument
// naming the option; finish() refuses an option no accessor asked for (a misspelt one must
// not be ignored).
class ChannelOptions {
 public:
  // `folder`: where relative file names are found (the robot file's folder, with its slash).
  explicit ChannelOptions(std::map<std::string, std::string> values, std::string folder = "")
      : values_(std::move(values)), folder_(std::move(folder)) {}
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string text(const std::string& name) const;  // required
  std::string path(const std::string& name) const;  // required; a relative name is taken from `folder`
  std::string text_or(const std::string& name, const std::string& fallback) const;
  double number_or(const std::string& name, double fallback, double min, double max) const;
  void finish() const;

 private:
  std::map<std::string, std::string> values_;
  std::string folder_;
  mutable std::set<std::string> asked_;
};

class ChannelRegistry {
 public:
  using InputFactory = std::function<std::unique_ptr<InputChannel>(const ChannelOptions&)>;
  using OutputFactory = std::function<std::unique_ptr<OutputChannel>(const ChannelOptions&)>;

  // The channels every build has: inputs "udp-devices", "udp-intranet" and "synthetic",
  // outputs "udp-motors" and "udp-intranet".
  static ChannelRegistry with_builtin_channels();

  void add_input(const std::string& name, InputFactory factory);
  void add_output(const std::string& name, OutputFactory factory);
  // Throw std::invalid_argument for an unknown name (listing the known ones) or bad options.
  std::unique_ptr<InputChannel> create_input(const std::string& name, const ChannelOptions& options) const;
  std::unique_ptr<OutputChannel> create_output(const std::string& name, const ChannelOptions& options) const;
  std::vector<std::string> input_names() const;
  std::vector<std::string> output_names() const;

 private:
  std::map<std::string, InputFactory> inputs_;
  std::map<std::string, OutputFactory> outputs_;
};

}  // namespace coulomb
