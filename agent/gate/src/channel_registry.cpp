#include "coulomb/gate/channel_registry.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "coulomb/gate/fixed_point_motors.h"
#include "coulomb/gate/synthetic_camera.h"
#include "coulomb/gate/udp_channels.h"
#include "coulomb/gate/udp_intranet.h"

namespace coulomb {
namespace {

template <typename Map>
std::string known(const Map& factories) {
  std::string names;
  for (const auto& [n, f] : factories) names += (names.empty() ? "" : ", ") + n;
  return names;
}

template <typename Map>
std::vector<std::string> names_of(const Map& factories) {
  std::vector<std::string> names;
  for (const auto& [n, f] : factories) names.push_back(n);
  return names;
}

}  // namespace

std::string ChannelOptions::text(const std::string& name) const {
  asked_.insert(name);
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("option '" + name + "' is required");
  return it->second;
}

std::string ChannelOptions::path(const std::string& name) const {
  const std::string p = text(name);
  if (p.empty()) throw std::invalid_argument("option '" + name + "' names no file");
  return p.front() == '/' ? p : folder_ + p;
}

std::string ChannelOptions::text_or(const std::string& name, const std::string& fallback) const {
  if (has(name)) return text(name);
  asked_.insert(name);  // known, though not given: finish() must not call it unknown
  return fallback;
}

double ChannelOptions::number_or(const std::string& name, double fallback, double min, double max) const {
  if (!has(name)) {
    asked_.insert(name);
    return fallback;
  }
  const std::string t = text(name);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  // Decimal notation only, as every coulomb file writes numbers: no hexadecimal, INF or NaN.
  const bool decimal = t.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (t.empty() || !decimal || end != t.c_str() + t.size() || errno != 0 || !std::isfinite(v))
    throw std::invalid_argument("option '" + name + "' is not a number: '" + t + "'");
  if (v < min || v > max)
    throw std::invalid_argument("option '" + name + "' = " + t + " is out of range (" + std::to_string(min) + " .. " +
                                std::to_string(max) + ")");
  return v;
}

void ChannelOptions::finish() const {
  for (const auto& [name, value] : values_)
    if (asked_.count(name) == 0) throw std::invalid_argument("unknown option '" + name + "'");
}

ChannelRegistry ChannelRegistry::with_builtin_channels() {
  ChannelRegistry r;
  r.add_input("udp-devices", [](const ChannelOptions& o) -> std::unique_ptr<InputChannel> {
    UdpDeviceInput::Config c;
    c.listen = parse_endpoint(o.text("listen"));
    c.max_age = Stamp::from_seconds(o.number_or("max_age", c.max_age.seconds(), 0.001, 10.0));
    const double per_read = o.number_or("max_datagrams_per_read", c.max_datagrams_per_read, 1, 4096);
    if (per_read != static_cast<int>(per_read)) throw std::invalid_argument("option 'max_datagrams_per_read' must be whole");
    c.max_datagrams_per_read = static_cast<int>(per_read);
    // "lockstep": the robot is stepped by a simulator's cycle ticks (coulomb serve).
    const std::string clock = o.text_or("clock", "wall");
    if (clock != "wall" && clock != "lockstep") throw std::invalid_argument("option 'clock' must be wall or lockstep");
    c.lockstep = clock == "lockstep";
    return std::make_unique<UdpDeviceInput>(c);
  });
  r.add_input("udp-intranet", [](const ChannelOptions& o) -> std::unique_ptr<InputChannel> {
    UdpIntranetInput::Config c;
    c.listen = parse_endpoint(o.text("listen"));
    c.key = IntranetKey::load(o.path("key"));
    const double per_read = o.number_or("max_datagrams_per_read", c.max_datagrams_per_read, 1, 4096);
    if (per_read != static_cast<int>(per_read)) throw std::invalid_argument("option 'max_datagrams_per_read' must be whole");
    c.max_datagrams_per_read = static_cast<int>(per_read);
    return std::make_unique<UdpIntranetInput>(std::move(c));
  });
  r.add_input("synthetic", [](const ChannelOptions&) -> std::unique_ptr<InputChannel> {
    return std::make_unique<SyntheticCamera>();
  });
  r.add_output("udp-motors", [](const ChannelOptions& o) -> std::unique_ptr<OutputChannel> {
    UdpActuatorOutput::Config c;
    c.local = parse_endpoint(o.text_or("local", "0.0.0.0:0"));
    c.motors = parse_endpoint(o.text("motors"));
    if (c.motors.port == 0) throw std::invalid_argument("option 'motors' needs a port (not 0)");
    return std::make_unique<UdpActuatorOutput>(c);
  });
  r.add_output("udp-intranet", [](const ChannelOptions& o) -> std::unique_ptr<OutputChannel> {
    UdpIntranetOutput::Config c;
    c.local = parse_endpoint(o.text_or("local", "0.0.0.0:0"));
    // "192.168.1.10:5100,192.168.1.12:5100": at most kMaxPeers, each with its port.
    const std::string peers = o.text("peers");
    for (std::size_t from = 0; from <= peers.size();) {
      const std::size_t comma = std::min(peers.find(',', from), peers.size());
      if (c.peers.size() == UdpIntranetOutput::kMaxPeers)
        throw std::invalid_argument("option 'peers' lists more than " + std::to_string(UdpIntranetOutput::kMaxPeers));
      c.peers.push_back(parse_endpoint(peers.substr(from, comma - from)));
      from = comma + 1;
    }
    c.key = IntranetKey::load(o.path("key"));
    return std::make_unique<UdpIntranetOutput>(std::move(c));
  });
  add_fixed_point_motors(r);
  return r;
}

void ChannelRegistry::add_input(const std::string& name, InputFactory factory) { inputs_[name] = std::move(factory); }
void ChannelRegistry::add_output(const std::string& name, OutputFactory factory) { outputs_[name] = std::move(factory); }

std::unique_ptr<InputChannel> ChannelRegistry::create_input(const std::string& name, const ChannelOptions& options) const {
  const auto it = inputs_.find(name);
  if (it == inputs_.end()) throw std::invalid_argument("unknown input channel '" + name + "' (known: " + known(inputs_) + ")");
  auto channel = it->second(options);
  options.finish();
  return channel;
}

std::unique_ptr<OutputChannel> ChannelRegistry::create_output(const std::string& name, const ChannelOptions& options) const {
  const auto it = outputs_.find(name);
  if (it == outputs_.end())
    throw std::invalid_argument("unknown output channel '" + name + "' (known: " + known(outputs_) + ")");
  auto channel = it->second(options);
  options.finish();
  return channel;
}

std::vector<std::string> ChannelRegistry::input_names() const { return names_of(inputs_); }
std::vector<std::string> ChannelRegistry::output_names() const { return names_of(outputs_); }

}  // namespace coulomb
